// Shallow-water finite-volume solver on a structured deck grid (docs/deckflow.md).
//
// Conserved variables h, hu, hv in deck axes (body x, y); bed z_b(x, y) (body z). Scheme:
// hydrostatic reconstruction (Audusse et al. 2004) of minmod-limited MUSCL states, HLLC
// flux, SSP-RK2 (Heun), CFL-adaptive sub-steps that land exactly on the requested times.
// Non-inertial forcing: effective gravity g_eff(r, t) = c0(t) + M(t) r per cell (body axes);
// its normal part g_n = -g_eff.z sets the pressure, its in-plane part drives the flow (the
// uniform part as a potential folded into the bed, the rest as a cell source), Coriolis
// -2 omega x u acts on the flow. Faces between a fluid cell and a non-fluid cell (or the
// grid edge) are boundary faces: reflecting walls, deck edges (dam-break inflow / free
// fall), open or prescribed-inflow boundaries, solved with the exact Riemann solver.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gw::deckflow {

inline constexpr double no_crest = std::numeric_limits<double>::infinity();

enum class FaceKind : uint8_t {
  wall,    // reflecting; crest = height above the bed (water above it is held: interior walls)
  edge,    // deck edge, bulwark of height crest (0: none): inflow when the sea exceeds the crest, else free fall
  open,    // transmissive outflow (deck continues beyond the domain); reflecting for inward flow
  inflow,  // prescribed state (in_h, in_un, in_ut); validation tanks
  discharge,  // prescribed inward discharge in_q per metre; depth from the outgoing characteristic
  level,      // prescribed depth in_h; velocity from the outgoing characteristic (critical at most)
};

// A face between fluid cell (i, j) and a non-fluid neighbour (or the grid boundary).
struct BoundaryFace {
  int i = 0, j = 0;
  int dir = 0;   // 0: x-face (normal +-x), 1: y-face
  int side = 1;  // +1: the face is on the cell's high side (east / north), -1: low side
  FaceKind kind = FaceKind::wall;
  double crest = no_crest;  // wall / bulwark height above the bed, m
  int panel = -1;           // index into Domain::wall_panels whose load this face carries, or -1
  int edge_a = -1, edge_b = -1;  // deck-edge points interpolated for this face (edge kind)
  double edge_w = 1.0;           // weight of edge_a
  double in_h = 0, in_un = 0, in_ut = 0;  // inflow kind: depth, outward-normal and tangential velocity
  double in_q = 0;                        // discharge kind: inward discharge per metre, m^2/s
  // Edge kind with a bulwark: the fraction of the face that is a freeing port (an opening down
  // to the deck), and whether its flap lets water out only.
  double port = 0;
  bool port_non_return = true;
  // The height above the bed the sea must exceed to come in through this face.
  double inflow_crest() const { return port > 0 && !port_non_return ? 0.0 : crest; }
};

// A load panel on a wall (a run of boundary faces with one normal) or on the deck (one cell).
struct Panel {
  int group = 0;  // index into Domain::groups
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // from the structure into the water
  double length = 0;  // wall panels: along-wall length, m
  double height = 0;  // wall panels: height, m (full area = length * height)
};

// An interior face between fluid cell (i, j) and its +x (dir 0) or +y (dir 1) neighbour whose
// beds differ by a step (a raised block given as bed, a steep deck break). Its flux keeps the
// momentum step relation (solver.cpp, step_flux), and the water on the low side presses on it
// hydrostatically over its wetted part m = min(h_low, dz), the force the flux takes from that
// water (docs/deckflow.md, "Bed steps").
struct StepFace {
  int i = 0, j = 0, dir = 0;
  int panel = -1;  // index into Domain::wall_panels carrying its load, or -1 (no load panel)
};

struct Domain {
  int nx = 0, ny = 0;
  double x0 = 0, y0 = 0, dx = 1, dy = 1;  // grid origin (corner) and cell size, deck axes
  std::vector<uint8_t> fluid;  // [ny * nx], row-major (j * nx + i); 1 = water may be there
  std::vector<double> zb;      // [ny * nx] bed elevation, body z
  std::vector<BoundaryFace> faces;
  std::vector<std::string> groups = {"deck"};  // group 0 is the deck (one panel per fluid cell)
  std::vector<Panel> wall_panels;
  std::vector<StepFace> step_faces;  // bed-step faces (scenario blocks of type bed, steep deck breaks)
  double rho = 1025.0;
  double xc(int i) const { return x0 + (i + 0.5) * dx; }
  double yc(int j) const { return y0 + (j + 0.5) * dy; }
  bool is_fluid(int i, int j) const {
    return i >= 0 && j >= 0 && i < nx && j < ny && fluid[size_t(j) * nx + i];
  }
  // Every (i, j, dir, side) where a fluid cell touches a non-fluid cell or the grid edge,
  // in a fixed order (rows, then columns, then W, E, S, N), kind = wall by default.
  std::vector<BoundaryFace> boundary_candidates() const;
};

enum class Limiter : uint8_t { minmod, mc };

struct Params {
  int order = 2;             // 1: first order; 2: MUSCL where wet
  Limiter limiter = Limiter::mc;  // slope limiter of the MUSCL reconstruction
  double cfl = 0.45;         // target Courant number of a stage (sum of x and y parts)
  double cfl_max = 0.5;      // positivity limit: a stage above it is redone with a smaller step
  double h_min = 1e-5;       // m: cells shallower carry no momentum and use first order
  double gn_floor = 0.05 * 9.81;  // m/s^2: g_n is clamped to at least this in the flux (g_n <= 0 flagged)
  double h_valid_max = no_crest;  // m: deeper water flags the shallow-water assumption as violated
  long max_substeps = 200000;     // per advance_to() call; more -> NumericalFailure (CFL not met)
  // A state no deck flow can reach stops the run (NumericalFailure naming the time, the cell and
  // its values): a non-finite value, a depth above h_abort or a speed above u_abort. Ship runs
  // set h_abort from the motion (docs/deckflow.md, "Numerical faults"); inf: no depth bound.
  double h_abort = no_crest;      // m
  double u_abort = 100.0;         // m/s
  bool drain_film = true;         // remove a film < h_min when nothing else is on deck (booked in film())
  int threads = 0;                // 0: OpenMP default
  // A stage runs on more than one thread only with at least this many active-box cells per
  // thread (and 16 rows per block): below it a fork/join per stage costs more than it gains
  // (a deck box of ~3700 cells gained 1.1x at best and ran 5x slower on a loaded host), so
  // deck runs use one thread and the study runs one case per core.
  long min_cells_per_thread = 16384;
  // Sweep only the active columns of each row (the cells within 3 of water or of a possible
  // inflow, row by row); false sweeps the whole active box, their bounding box, as before:
  // the same result bit for bit (tested), only slower.
  bool active_columns = true;
};

// Effective gravity field g_eff(r) = c0 + M r (body axes, r = (x, y, z) of the point) and
// the angular velocity (body axes) for Coriolis, at one time.
struct Field {
  Eigen::Vector3d c0 = Eigen::Vector3d(0, 0, -9.81);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
};

// Time-dependent inputs of a run.
class Environment {
 public:
  virtual ~Environment() = default;
  virtual Field field(double t) const = 0;
  virtual int n_edge_points() const { return 0; }
  // Per deck-edge point: relative elevation of the sea above the edge (m, > 0 submerged) and
  // the water velocity relative to the deck point in deck axes (vx, vy).
  virtual void edge(double /*t*/, double* /*elev*/, double* /*vx*/, double* /*vy*/) const {}
};

// What happened in one output interval (since the last reset_interval()).
struct IntervalStats {
  double max_depth = 0;        // m, over sub-step ends
  double min_gn = 1e300;       // m/s^2, raw normal effective gravity over wet cells and stages
  bool depth_exceeded = false; // max_depth > Params::h_valid_max
  bool gn_nonpositive = false; // some wet cell had g_n <= 0 (water held, pressure zero)
  long substeps = 0;
  bool skipped_dry = false;    // at least part of the interval was skipped (no water, no inflow)
};

// CPU seconds of the calling thread per phase (diagnostics printed by bench/deckflow.cpp):
// the fused row sweeps (primitives, slopes, faces, update), the boundary faces, the load
// maxima, and the step control (active box, budget).
struct Timing {
  double sweep = 0, boundary = 0, loads = 0, other = 0;
  double box_cells = 0;  // cells of the active box summed over accepted sub-steps
  double active_cells = 0;  // fluid cells inside the active columns of their rows (the cells the sweep updates), summed likewise
};

class Solver {
 public:
  Solver(Domain d, Params p, const Environment& env);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  const Domain& domain() const { return d_; }
  const Params& params() const { return p_; }
  double time() const { return t_; }
  void set_time(double t) { t_ = t; }

  // Unpadded row-major [ny * nx] state; non-fluid cells are forced to zero.
  void set_state(const std::vector<double>& h, const std::vector<double>& hu, const std::vector<double>& hv);
  // Still water whose surface is the equilibrium under the uniform part of the effective
  // gravity at the current time, passing `level` above the bed datum at the reference point.
  void set_at_rest(double level);
  std::vector<double> h() const, hu() const, hv() const;  // unpadded copies
  double h_at(int i, int j) const;
  double hu_at(int i, int j) const;
  double hv_at(int i, int j) const;

  // Advances to t_target (> time()) with CFL-adaptive sub-steps, the last landing on it.
  void advance_to(double t_target);

  // Mass budget (m^3) since set_state(): volume now, cumulative inflow and outflow through
  // boundary faces, the drained film, and water removed by clipping round-off negatives
  // (should be ~0; it is not part of the budget, so a positivity failure shows as mass error).
  double volume() const;
  double initial_volume() const { return v0_; }
  double inflow() const { return inflow_; }
  double outflow() const { return outflow_; }
  double clipped() const { return clipped_; }
  double film() const { return film_; }  // drained residual film (Params::drain_film)
  long total_substeps() const { return total_steps_; }
  const Timing& timing() const;

  // Loads. Deck panel k is the k-th fluid cell in row-major order.
  int n_deck_panels() const { return int(deck_cells_.size()); }
  const std::vector<int>& deck_cells() const { return deck_cells_; }  // unpadded cell index
  // Maxima over the sub-step ends of the current interval (N); wetted area at the maximum.
  const std::vector<double>& deck_force_max() const { return deck_fmax_; }
  const std::vector<double>& wall_force_max() const { return wall_fmax_; }
  const std::vector<double>& wall_wetted_at_max() const { return wall_wet_; }
  // Instantaneous loads of the current state: normal force per wall panel (N), and wetted area.
  void wall_forces_now(std::vector<double>& force, std::vector<double>& wetted) const;
  void deck_forces_now(std::vector<double>& force) const;
  const IntervalStats& interval() const { return stats_; }
  // Starts a new output interval; include_current: the maxima start from the current state.
  void reset_interval(bool include_current = false);

 struct Impl;  // padded arrays and kernels (solver.cpp)

 private:
  Domain d_;
  Params p_;
  const Environment& env_;
  Impl* m_;
  double t_ = 0;
  double v0_ = 0, inflow_ = 0, outflow_ = 0, clipped_ = 0, film_ = 0;
  long total_steps_ = 0;
  std::vector<int> deck_cells_;
  std::vector<double> deck_fmax_, wall_fmax_, wall_wet_;
  IntervalStats stats_;
  void loads_update(int r0, int r1, int c0, int c1, bool deck);  // over the cells of that box
  // Throws NumericalFailure when a cell of the active box holds a non-finite value or exceeds
  // h_abort / u_abort, naming the time, the cell (i, j, x, y) and its h, u, v; `what` says what
  // tripped the check. Returns when no cell does.
  void check_state(const char* what) const;
  void loads_deck(int r0, int r1, int c0, int c1);
};

}  // namespace gw::deckflow
