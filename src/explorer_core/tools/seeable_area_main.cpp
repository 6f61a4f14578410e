// seeable_area: the free area of a world that a lidar can see from the poses a disc robot reaches
// from a start, and optionally how much of it a saved map knows. ROS-free (explorer_core only).
//
//   seeable_area WORLD.yaml X Y [--radius 0.177] [--range 12] [--fov 360] [--step 0.25]
//                [--map MAP.yaml] [--cache DIR] [--mask-out FILE.pgm]
//                [--path PATH.csv [--beams 360] [--share 0.95]]
//
// Prints key=value lines: seeable_m2, reachable_m2 (free area under the reachable discs), poses,
// mask_file (with --cache or --mask-out), cached (1: the mask came from the cache), seconds; with
// --map also known_seeable_m2 and coverage = known / seeable. The mask is a PGM of the world's size
// (255 = seeable free cell, top row = largest y, like the world's image), cached as
// DIR/seeable_<hash>.pgm with the hash over the world's YAML and image bytes, the start's component
// (its smallest cell index), radius, range, fov and step: every start in one component shares it.
// --path replays a lidar of --beams beams over --fov (the simulator's beam layout) and --range from
// every pose of an exploration's path.csv against the world (perfect odometry in the simulator;
// --beams 0: the seeable area's dense full circle, an ideal lidar, as the oracle tour's views) and
// prints path_seen_m2, path_coverage (share of the seeable cells seen), path_distance_m, and the
// time and distance at which the seen share first reached --share: path_t_share_s,
// path_distance_share_m (both "inf" when it never did).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/core.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "explorer_core/map_io.h"
#include "seeable_area.h"
#include "tool_cli.h"

namespace
{
namespace sa = explorer_core::seeable;
namespace tool_cli = explorer_core::tool_cli;
using tool_cli::parseDouble;
using tool_cli::readFile;

int usage(const char* why)
{
  std::fprintf(stderr,
               "seeable_area: %s\nusage: seeable_area WORLD.yaml X Y [--radius M] [--range M] [--fov DEG] "
               "[--step M] [--map MAP.yaml] [--cache DIR] [--mask-out FILE.pgm] [--path PATH.csv [--beams N] "
               "[--share S]]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc < 4)
    return usage("needs WORLD.yaml X Y");
  const std::string world_yaml = argv[1];
  double x = 0, y = 0;
  if (!parseDouble(argv[2], x) || !parseDouble(argv[3], y))
    return usage((std::string("start X Y not numbers: '") + argv[2] + "' '" + argv[3] + "'").c_str());
  sa::Params p;
  std::string map_yaml, cache_dir, mask_out, path_csv;
  double beams = 360, share = 0.95;
  for (int i = 4; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      return usage((a + " needs a value").c_str());
    const char* v = argv[++i];
    auto num = [&](double& dst, double lo, double hi) { tool_cli::numberOption("seeable_area", a, v, lo, hi, dst); };
    if (a == "--radius")
      num(p.robot_radius, 0.0, 10.0);
    else if (a == "--range")
      num(p.range, 0.01, 200.0);
    else if (a == "--fov")
      num(p.fov_deg, 1e-6, 360.0);
    else if (a == "--step")
      num(p.pose_step, 1e-3, 10.0);
    else if (a == "--map")
      map_yaml = v;
    else if (a == "--cache")
      cache_dir = v;
    else if (a == "--mask-out")
      mask_out = v;
    else if (a == "--path")
      path_csv = v;
    else if (a == "--beams")
      num(beams, 0, 100000);
    else if (a == "--share")
      num(share, 0.0, 1.0);
    else
      return usage(("unknown option " + a).c_str());
  }

  const auto t0 = std::chrono::steady_clock::now();
  explorer_core::LoadedMap world;
  std::string error;
  if (!explorer_core::loadMap(world_yaml, world, error))
  {
    std::fprintf(stderr, "seeable_area: world: %s\n", error.c_str());
    return 1;
  }
  const auto& g = world.grid.geometry;
  sa::Component comp;
  if (!sa::reachableComponent(world.grid, x, y, p.robot_radius, comp, error))
  {
    std::fprintf(stderr, "seeable_area: %s: %s\n", world_yaml.c_str(), error.c_str());
    return 1;
  }

  std::string cache_file;
  if (!cache_dir.empty())
  {
    std::string yaml_bytes, image_bytes;
    if (!readFile(world_yaml, yaml_bytes) || !readFile(world.metadata.image_path, image_bytes))
    {
      std::fprintf(stderr, "seeable_area: cannot read %s or its image %s\n", world_yaml.c_str(),
                   world.metadata.image_path.c_str());
      return 1;
    }
    // Bump the version when the algorithm changes, so stale masks are not reused.
    const double key[] = { 1.0 /*version*/, static_cast<double>(comp.key), p.robot_radius, p.range, p.fov_deg,
                           p.pose_step };
    uint64_t h = sa::fnv1a(yaml_bytes.data(), yaml_bytes.size());
    h = sa::fnv1a(image_bytes.data(), image_bytes.size(), h);
    h = sa::fnv1a(key, sizeof(key), h);
    char name[64];
    std::snprintf(name, sizeof(name), "/seeable_%016llx.pgm", static_cast<unsigned long long>(h));
    ::mkdir(cache_dir.c_str(), 0755);  // one level; the caller makes the parents
    cache_file = cache_dir + name;
  }

  cv::Mat seeable;
  bool cached = false;
  int poses = 0;
  struct stat st;
  if (!cache_file.empty() && ::stat(cache_file.c_str(), &st) == 0)  // imread warns about a missing file
  {
    cv::Mat img = cv::imread(cache_file, cv::IMREAD_GRAYSCALE);
    if (!img.empty() && img.rows == g.height && img.cols == g.width)
    {
      cv::flip(img, seeable, 0);
      cached = true;
    }
  }
  if (!cached)
    seeable = sa::seeableMask(world.grid, comp, p, &poses);
  cv::Mat image;
  cv::flip(seeable, image, 0);  // top row = largest y, as the world's image
  if (!cache_file.empty() && !cached)
  {
    // Written under a temporary name and renamed: a concurrent reader never sees half a file.
    const std::string tmp = cache_file + ".tmp" + std::to_string(::getpid()) + ".pgm";
    if (!cv::imwrite(tmp, image) || std::rename(tmp.c_str(), cache_file.c_str()) != 0)
      std::fprintf(stderr, "seeable_area: could not write the cache file %s\n", cache_file.c_str());
  }
  if (!mask_out.empty() && !cv::imwrite(mask_out, image))
  {
    std::fprintf(stderr, "seeable_area: could not write --mask-out %s\n", mask_out.c_str());
    return 1;
  }

  const double cell_m2 = g.resolution * g.resolution;
  const long seeable_cells = cv::countNonZero(seeable);
  std::printf("seeable_m2=%.3f\n", seeable_cells * cell_m2);
  std::printf("reachable_m2=%.3f\n", sa::reachableFootprintCells(world.grid, comp, p.robot_radius) * cell_m2);
  std::printf("poses=%d\n", poses);
  std::printf("cached=%d\n", cached ? 1 : 0);
  if (!mask_out.empty())
    std::printf("mask_file=%s\n", mask_out.c_str());
  else if (!cache_file.empty())
    std::printf("mask_file=%s\n", cache_file.c_str());
  if (!map_yaml.empty())
  {
    explorer_core::LoadedMap map;
    if (!explorer_core::loadMap(map_yaml, map, error))
    {
      std::fprintf(stderr, "seeable_area: --map: %s\n", error.c_str());
      return 1;
    }
    const sa::Coverage c = sa::coverage(world.grid, seeable, map.grid);
    std::printf("known_seeable_m2=%.3f\n", c.known * cell_m2);
    std::printf("coverage=%.4f\n", c.ratio());
  }
  if (!path_csv.empty())
  {
    std::vector<sa::PathPose> path;
    if (!sa::readPathCsv(path_csv, path, error))
    {
      std::fprintf(stderr, "seeable_area: --path: %s\n", error.c_str());
      return 1;
    }
    const int n_beams = static_cast<int>(std::lround(beams));
    const sa::PathCoverage c =
        sa::pathCoverage(world.grid, seeable, path,
                         n_beams > 0 ? sa::lidarAngles(n_beams, p.fov_deg) : sa::denseAngles(p.range, g.resolution),
                         p.range, share);
    std::printf("path_poses=%zu\n", path.size());
    std::printf("path_seen_m2=%.3f\n", c.seen * cell_m2);
    std::printf("path_coverage=%.4f\n", c.ratio());
    std::printf("path_distance_m=%.3f\n", c.distance);
    if (c.t_share >= 0.0)
      std::printf("path_t_share_s=%.2f\npath_distance_share_m=%.3f\n", c.t_share, c.distance_share);
    else
      std::printf("path_t_share_s=inf\npath_distance_share_m=inf\n");
  }
  std::printf("seconds=%.2f\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
