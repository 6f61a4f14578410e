// libFuzzer harness: explorer_core::loadMap on arbitrary YAML and image bytes.
// Input: byte 0 picks the image's file name (bit 0: map.png, else map.pgm), then the YAML text up to
// the first NUL byte, then the image file's bytes. Both are written to a private folder and loaded.
// The loader must refuse bad input with an error naming the file, never crash, and what it accepts
// must be a valid grid.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "explorer_core/map_io.h"

namespace
{
const std::string& folder()
{
  static const std::string dir = [] {
    std::string d = (access("/dev/shm", W_OK) == 0 ? std::string("/dev/shm") : std::string("/tmp")) +
                    "/explorer_fuzz_map_" + std::to_string(getpid());
    std::string cmd = "mkdir -p '" + d + "'";
    if (std::system(cmd.c_str()) != 0)
      std::abort();
    // Removed at exit; the command is kept in a plain buffer, which outlives the static strings.
    static char rm[512];
    std::snprintf(rm, sizeof(rm), "rm -rf '%s'", d.c_str());
    std::atexit([] {
      if (std::system(rm) != 0)
        std::fprintf(stderr, "fuzz_map_load: could not run %s\n", rm);
    });
    return d;
  }();
  return dir;
}

void write(const std::string& path, const uint8_t* data, std::size_t size)
{
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

/// The harness only loads images from its own folder: an input naming /dev/zero or a FIFO would
/// test the operating system, not the loader.
bool namesOutsideFile(const std::string& yaml)
{
  try
  {
    const YAML::Node root = YAML::Load(yaml);
    if (!root.IsMap() || !root["image"] || !root["image"].IsScalar())
      return false;
    const std::string image = root["image"].Scalar();
    return image.find('/') != std::string::npos || image.find("..") != std::string::npos;
  }
  catch (const YAML::Exception&)
  {
    return false;
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  if (size < 1 || size > (1u << 20))
    return 0;
  const std::string image_name = (data[0] & 1) ? "map.png" : "map.pgm";
  const uint8_t* text = data + 1;
  const std::size_t rest = size - 1;
  const void* nul = std::memchr(text, 0, rest);
  const std::size_t yaml_len = nul ? static_cast<std::size_t>(static_cast<const uint8_t*>(nul) - text) : rest;
  const std::string yaml(reinterpret_cast<const char*>(text), yaml_len);
  if (namesOutsideFile(yaml))
    return 0;
  const uint8_t* image = text + yaml_len + (nul ? 1 : 0);
  const std::size_t image_len = rest - yaml_len - (nul ? 1 : 0);

  const std::string yaml_path = folder() + "/map.yaml";
  std::remove((folder() + "/map.png").c_str());
  std::remove((folder() + "/map.pgm").c_str());
  write(yaml_path, text, yaml_len);
  write(folder() + "/" + image_name, image, image_len);

  explorer_core::LoadedMap map;
  std::string error;
  if (explorer_core::loadMap(yaml_path, map, error))
  {
    std::string why;
    if (!map.grid.valid(&why))
    {
      std::fprintf(stderr, "loadMap accepted an invalid grid: %s\n", why.c_str());
      std::abort();
    }
    for (int8_t v : map.grid.data)
      if (map.metadata.mode != explorer_core::MapMode::kRaw && v != -1 && (v < 0 || v > 100))
      {
        std::fprintf(stderr, "loadMap produced the cell value %d\n", v);
        std::abort();
      }
  }
  else if (error.compare(0, yaml_path.size(), yaml_path) != 0)
  {
    std::fprintf(stderr, "loadMap error does not name the file: '%s'\n", error.c_str());
    std::abort();
  }
  return 0;
}
