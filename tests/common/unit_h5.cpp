// HDF5 handoff: tmp+rename, schema/version checks, attributes from the registry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gw/errors.h"
#include "gw/h5.h"

namespace fs = std::filesystem;

static fs::path tmpdir() {
  fs::path d = fs::path(GW_BINARY_DIR) / "test-tmp" / "h5";
  fs::create_directories(d);
  return d;
}

// Writes every required dataset of the writer's schema with filler data: symbolic dims
// become 2, "{group}" becomes "deck". Keeps these tests independent of what the stages'
// schemas grow to contain.
static void fill_required(gw::h5::Writer& w) {
  for (const auto& d : w.file_schema().datasets) {
    if (d.optional) continue;
    std::string path = d.path;
    for (size_t b; (b = path.find('{')) != std::string::npos;) path.replace(b, path.find('}', b) - b + 1, "deck");
    bool exists = true;
    for (size_t q = 1; exists && q != std::string::npos; q = path.find('/', q + 1))
      exists = H5Lexists(w.file(), path.substr(0, path.find('/', q + 1)).c_str(), H5P_DEFAULT) > 0;
    if (exists) continue;  // written by the test itself
    gw::h5::Dims dims;
    if (d.dims != "scalar") {
      std::string t = d.dims.substr(1, d.dims.size() - 2);
      size_t pos = 0;
      while (pos <= t.size()) {
        size_t c = t.find(',', pos);
        std::string tok = t.substr(pos, c == std::string::npos ? std::string::npos : c - pos);
        tok.erase(0, tok.find_first_not_of(' '));
        dims.push_back(!tok.empty() && std::isdigit(static_cast<unsigned char>(tok[0])) ? std::stoul(tok) : 2);
        if (c == std::string::npos) break;
        pos = c + 1;
      }
    }
    size_t n = 1;
    for (auto x : dims) n *= x;
    if (d.type == "f64") { std::vector<double> v(n, 1.0); w.write(path, v.data(), dims); }
    else if (d.type == "f32") { std::vector<float> v(n, 1.0f); w.write(path, v.data(), dims); }
    else if (d.type == "i32") { std::vector<int32_t> v(n, 1); w.write(path, v.data(), dims); }
    else if (d.type == "i64") { std::vector<int64_t> v(n, 1); w.write(path, v.data(), dims); }
    else if (d.type == "u8") { std::vector<uint8_t> v(n, 1); w.write(path, v.data(), dims); }
    else if (d.type == "str") w.write(path, std::vector<std::string>(n, "x"));
  }
}

static gw::Provenance prov() {
  auto p = gw::Provenance::make("test", "unit_h5");
  return p;
}

TEST(H5, RoundTripAndAttributes) {
  fs::path f = tmpdir() / "motion.h5";
  fs::remove(f);
  {
    gw::h5::Writer w(f, "greenwater.hydro", prov());
    fill_required(w);
    EXPECT_TRUE(fs::exists(f.string() + ".tmp"));
    EXPECT_FALSE(fs::exists(f));
    w.commit();
  }
  EXPECT_TRUE(fs::exists(f));
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
  gw::h5::Reader r(f, "greenwater.hydro");
  gw::h5::Dims d;
  auto am = r.read_f64("/added_mass", &d, 3);
  EXPECT_EQ(d, (gw::h5::Dims{2, 6, 6}));
  EXPECT_EQ(am, std::vector<double>(72, 1.0));
  EXPECT_EQ(r.attr_string("/omega", "units"), "rad/s");
  EXPECT_EQ(r.attr_string("/", "tool"), "test");
  EXPECT_EQ(r.attr_string("/", "schema"), "greenwater.hydro");
}

TEST(H5, UncommittedWriterLeavesNothing) {
  fs::path f = tmpdir() / "partial.h5";
  fs::remove(f);
  {
    gw::h5::Writer w(f, "greenwater.hydro", prov());
    w.write("/omega", std::vector<double>{1.0});
  }
  EXPECT_FALSE(fs::exists(f));
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}

TEST(H5, CommitRequiresSchemaDatasets) {
  fs::path f = tmpdir() / "incomplete.h5";
  gw::h5::Writer w(f, "greenwater.hydro", prov());
  w.write("/omega", std::vector<double>{1.0});
  EXPECT_THROW(w.commit(), gw::InternalError);
}

TEST(H5, UnknownDatasetIsRefused) {
  fs::path f = tmpdir() / "unknown.h5";
  gw::h5::Writer w(f, "greenwater.hydro", prov());
  EXPECT_THROW(w.write("/not_in_schema", std::vector<double>{1.0}), gw::InternalError);
}

TEST(H5, WrongSchemaNamesRebuildTarget) {
  fs::path f = tmpdir() / "rao_as_hydro.h5";
  {
    gw::h5::Writer w(f, "greenwater.rao", prov());
    fill_required(w);
    w.commit();
  }
  try {
    gw::h5::Reader r(f, "greenwater.hydro");
    FAIL();
  } catch (const gw::BadFile& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("greenwater.rao"), std::string::npos) << m;
    EXPECT_NE(m.find("make -f Makefile.pipeline hydro"), std::string::npos) << m;
    EXPECT_EQ(e.code(), gw::Exit::bad_file);
  }
}

TEST(H5, TruncatedAndForeignFiles) {
  fs::path f = tmpdir() / "foreign.h5";
  { std::ofstream(f) << "this is not hdf5"; }
  EXPECT_THROW(gw::h5::Reader(f, "greenwater.hydro"), gw::BadFile);
  EXPECT_THROW(gw::h5::Reader(tmpdir() / "missing.h5", "greenwater.hydro"), gw::BadFile);
  // A real file cut short.
  fs::path good = tmpdir() / "whole.h5";
  {
    gw::h5::Writer w(good, "greenwater.motion", prov());
    gw::h5::Dims big = {20000, 3};
    std::vector<double> v(60000, 1.0);
    w.write("/body/position", v.data(), big);  // large enough that a third of the file cuts it
    for (const auto& d : w.file_schema().datasets)
      if (d.path == "/body/position") {
        EXPECT_FALSE(d.optional);
      }
    fill_required(w);
    w.commit();
  }
  fs::path cut = tmpdir() / "cut.h5";
  fs::copy_file(good, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 3);
  EXPECT_THROW(
      {
        gw::h5::Reader r(cut, "greenwater.motion");
        r.read_f64("/body/position");
      },
      gw::BadFile);
}

TEST(H5, SchemaPathWildcards) {
  EXPECT_TRUE(gw::schema::path_matches("/surfaces/{group}/pressure", "/surfaces/deck/pressure"));
  EXPECT_FALSE(gw::schema::path_matches("/surfaces/{group}/pressure", "/surfaces/deck/x/pressure"));
  EXPECT_FALSE(gw::schema::path_matches("/surfaces/{group}/pressure", "/surfaces//pressure"));
}

TEST(H5, StringDatasetsRoundTrip) {
  // A loads-schema header plus one UTF-8 string dataset, written through the C API the way
  // Writer did before checksums (variable-length), read back with Reader (character sets must
  // match for HDF5 to read).
  fs::path f = tmpdir() / "strings.h5";
  {
    hid_t file = H5Fcreate(f.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    hid_t st = H5Tcopy(H5T_C_S1);
    H5Tset_size(st, H5T_VARIABLE);
    H5Tset_cset(st, H5T_CSET_UTF8);
    hid_t scalar = H5Screate(H5S_SCALAR);
    const char* name = "greenwater.loads";
    hid_t a = H5Acreate2(file, "schema", st, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, st, &name);
    H5Aclose(a);
    int64_t v = gw::schema::find("greenwater.loads").version;
    a = H5Acreate2(file, "schema_version", H5T_NATIVE_INT64, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_INT64, &v);
    H5Aclose(a);
    const char* names[2] = {"deck", "bulwark_pört"};
    hsize_t n = 2;
    hid_t sp = H5Screate_simple(1, &n, nullptr);
    hid_t ds = H5Dcreate2(file, "/surface_names", st, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, st, H5S_ALL, H5S_ALL, H5P_DEFAULT, names);
    H5Dclose(ds);
    H5Sclose(sp);
    H5Sclose(scalar);
    H5Tclose(st);
    H5Fclose(file);
  }
  gw::h5::Reader r(f, "greenwater.loads");
  auto v = r.read_strings("/surface_names");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], "deck");
  EXPECT_EQ(v[1], "bulwark_pört");
  EXPECT_EQ(r.attr_string("/", "schema"), "greenwater.loads");
}

TEST(H5, ReadF32OrF64) {
  // greenwater.deckflow (v2 on) stores panel series as f32: read_f32_or_f64 returns them as double
  // (exactly: every float is a double), reads f64 datasets alike, and refuses integers.
  fs::path f = tmpdir() / "f32.h5";
  const std::vector<float> v = {0.0f, 1.0f / 3.0f, 1.5e-30f, 3.4e38f, -2.5f, 7.0f};
  {
    gw::h5::Writer w(f, "greenwater.deckflow", prov());
    w.write("/surfaces/deck/pressure", v.data(), {3, 2}, true);
    w.write("/time", std::vector<double>{0.1, 0.2, 1.0 / 3.0});
    fill_required(w);
    w.commit();
  }
  gw::h5::Reader r(f, "greenwater.deckflow");
  gw::h5::Dims d;
  const auto x = r.read_f32_or_f64("/surfaces/deck/pressure", &d, 2);
  EXPECT_EQ(d, (gw::h5::Dims{3, 2}));
  ASSERT_EQ(x.size(), v.size());
  for (size_t k = 0; k < v.size(); ++k) EXPECT_EQ(x[k], double(v[k])) << k;
  EXPECT_EQ(r.read_f32_or_f64("/time"), (std::vector<double>{0.1, 0.2, 1.0 / 3.0}));
  EXPECT_THROW(r.read_f32_or_f64("/surfaces/deck/pressure", nullptr, 1), gw::BadFile);  // rank
  EXPECT_THROW(r.read_f32_or_f64("/validity/substeps"), gw::BadFile);                // i32
  EXPECT_THROW(r.read_f32_or_f64("/no/such"), gw::BadFile);
  try {
    r.read_f32_or_f64("/validity/substeps");
  } catch (const gw::BadFile& e) {
    EXPECT_NE(std::string(e.what()).find("not f32 or f64"), std::string::npos) << e.what();
  }
}

// Corruption at rest (issue 12, docs/file-formats.md "Storage and checksums"): what the Writer
// lays down so that HDF5 checks every byte a reader uses.
TEST(H5, EveryDatasetAndAttributeIsChecksummed) {
  fs::path f = tmpdir() / "checksums.h5";
  {
    gw::h5::Writer w(f, "greenwater.loads", prov());
    std::vector<double> t(1000);
    for (size_t i = 0; i < t.size(); ++i) t[i] = 0.1 * double(i);
    w.write("/time", t.data(), {t.size()}, true);
    w.write("/surface_names", std::vector<std::string>{"deck", "bulwark_p\xc3\xb6rt", ""});
    w.write_scalar("/surfaces/deck/stats/max_pressure/threshold", 2.5);
    w.write("/surfaces/deck/stats/max_pressure/peaks", std::vector<double>{});
    w.attr("/", "paths", std::vector<std::string>{"a", "bcd"});
    for (int i = 0; i < 20; ++i) w.attr("/", "extra" + std::to_string(i), double(i));  // past HDF5's 8 compact
    fill_required(w);
    w.commit();
  }
  gw::h5::Handle file(H5Fopen(f.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  H5F_info2_t fi;
  ASSERT_GE(H5Fget_info2(file.get(), &fi), 0);
  EXPECT_EQ(fi.super.version, 3u);  // 1.10 format: checksummed superblock, headers, chunk indexes
  auto filters = [&](const char* path) {
    gw::h5::Handle ds(H5Dopen2(file.get(), path, H5P_DEFAULT), H5Dclose);
    gw::h5::Handle dcpl(H5Dget_create_plist(ds.get()), H5Pclose);
    std::vector<H5Z_filter_t> v;
    if (H5Pget_layout(dcpl.get()) == H5D_COMPACT) v.push_back(-1);
    for (int i = 0; i < H5Pget_nfilters(dcpl.get()); ++i) {
      unsigned flags = 0, cd[8];
      size_t ncd = 8;
      v.push_back(H5Pget_filter2(dcpl.get(), unsigned(i), &flags, &ncd, cd, 0, nullptr, nullptr));
    }
    return v;
  };
  // Compressed: the checksum comes last on write, so first on read (before inflating).
  EXPECT_EQ(filters("/time"), (std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE, H5Z_FILTER_FLETCHER32}));
  EXPECT_EQ(filters("/surfaces/deck/normal_force"), std::vector<H5Z_filter_t>{H5Z_FILTER_FLETCHER32});
  EXPECT_EQ(filters("/surface_names"), std::vector<H5Z_filter_t>{H5Z_FILTER_FLETCHER32});
  // Scalars and empty datasets cannot be chunked: compact, inside the checksummed header.
  EXPECT_EQ(filters("/surfaces/deck/stats/max_pressure/threshold"), std::vector<H5Z_filter_t>{-1});
  EXPECT_EQ(filters("/surfaces/deck/stats/max_pressure/peaks"), std::vector<H5Z_filter_t>{-1});
  // No variable-length strings (their global heap has no checksum).
  {
    gw::h5::Handle ds(H5Dopen2(file.get(), "/surface_names", H5P_DEFAULT), H5Dclose);
    gw::h5::Handle ty(H5Dget_type(ds.get()), H5Tclose);
    EXPECT_EQ(H5Tis_variable_str(ty.get()), 0);
    gw::h5::Handle a(H5Aopen(file.get(), "input_paths", H5P_DEFAULT), H5Aclose);
    gw::h5::Handle aty(H5Aget_type(a.get()), H5Tclose);
    EXPECT_EQ(H5Tis_variable_str(aty.get()), 0);
  }
  // Attributes and group members stay in the object headers (no dense heap storage).
  H5O_info_t oi;
  ASSERT_GE(H5Oget_info2(file.get(), &oi, H5O_INFO_META_SIZE | H5O_INFO_NUM_ATTRS), 0);
  EXPECT_GT(oi.num_attrs, 28u);
  EXPECT_EQ(oi.meta_size.attr.heap_size, 0u);
  EXPECT_EQ(oi.meta_size.attr.index_size, 0u);
  H5G_info_t gi;
  ASSERT_GE(H5Gget_info_by_name(file.get(), "/surfaces/deck", &gi, H5P_DEFAULT), 0);
  EXPECT_EQ(gi.storage_type, H5G_STORAGE_TYPE_COMPACT);
  // Read back through the Reader, strings included.
  gw::h5::Reader r(f, "greenwater.loads");
  EXPECT_TRUE(r.checksummed());
  EXPECT_EQ(r.read_strings("/surface_names"), (std::vector<std::string>{"deck", "bulwark_p\xc3\xb6rt", ""}));
  EXPECT_EQ(r.attr_strings("/", "paths"), (std::vector<std::string>{"a", "bcd"}));
  EXPECT_EQ(r.attr_string("/", "schema"), "greenwater.loads");
  EXPECT_EQ(r.read_scalar("/surfaces/deck/stats/max_pressure/threshold"), 2.5);
  EXPECT_EQ(r.read_f64("/surfaces/deck/stats/max_pressure/peaks").size(), 0u);
  EXPECT_EQ(r.read_f64("/time")[999], 0.1 * 999);
  EXPECT_EQ(r.attr_f64s("/", "extra7"), std::vector<double>{7.0});
  EXPECT_TRUE(r.attr_is_string("/", "tool"));
  EXPECT_FALSE(r.attr_is_string("/", "schema_version"));
}

TEST(H5, AttributeTooLargeForAHeaderIsRefused) {
  gw::h5::Writer w(tmpdir() / "bigattr.h5", "greenwater.loads", prov());
  EXPECT_THROW(w.attr("/", "big", std::string(gw::h5::Writer::max_attribute_bytes + 1, 'x')), gw::InternalError);
  EXPECT_NO_THROW(w.attr("/", "fits", std::string(gw::h5::Writer::max_attribute_bytes, 'x')));
}
