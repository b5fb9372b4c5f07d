// Prints docs/file-formats.md from the schema registry: build/bin/gw-schema-doc > docs/file-formats.md
#include <cstdio>

#include "gw/schema.h"

int main() {
  std::fputs(gw::schema::render_markdown().c_str(), stdout);
  return 0;
}
