// libFuzzer target: the map_server file reader (YAML + image) must answer every input with a
// map or a MapFileError, never a crash, a hang or another exception type.
//
// Input layout: the bytes before the first 0x00 are the YAML text, the rest is the image file.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

#include "tmrrt/map2d/map_io.h"

namespace {

std::string scratchDir() {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/tmrrt_fuzz_map_XXXXXX";
    const char* d = mkdtemp(tmpl);
    return std::string(d != nullptr ? d : "/tmp");
  }();
  return dir;
}

void writeFile(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::size_t split = 0;
  while (split < size && data[split] != 0) ++split;
  const std::string dir = scratchDir();
  writeFile(dir + "/map.yaml", data, split);
  const std::size_t image_start = split < size ? split + 1 : size;
  // The image is written under both names the corpus uses, so YAML mutations that keep the name
  // reach the image decoder.
  writeFile(dir + "/map.pgm", data + image_start, size - image_start);
  writeFile(dir + "/map.png", data + image_start, size - image_start);
  try {
    const tmrrt::map2d::Map2D map = tmrrt::map2d::loadMap(dir + "/map.yaml");
    // A loaded map must be internally consistent.
    if (!map.treeAndRasterAgree()) __builtin_trap();
  } catch (const tmrrt::map2d::MapFileError&) {
    // the expected answer to bad input
  }
  return 0;
}
