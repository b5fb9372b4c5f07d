// relmotion: thin executable over the gw_relmotion library (docs/relmotion.md).
#include "gw/relmotion.h"

int main(int argc, char** argv) { return gw::relmotion::main_entry(argc, argv); }
