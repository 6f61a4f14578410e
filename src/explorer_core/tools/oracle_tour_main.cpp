// oracle_tour: a short tour of viewpoints from a start that sees a share (95 %) of a world's seeable
// area (oracle_tour.h), the yardstick of an exploration's time. ROS-free (explorer_core only).
//
//   oracle_tour WORLD.yaml X Y [--radius 0.177] [--range 12] [--fov 360] [--step 0.5] [--share 0.95]
//               [--speed 0.3] [--mask SEEABLE.pgm] [--seeable-step 0.25] [--cache DIR] [--tour-out FILE.csv]
//
// --mask is seeable_area's mask of the same world, start component, radius and range (its
// mask_file); without it the mask is computed here with --seeable-step. Prints key=value lines:
// oracle_length_m, oracle_time_s (length / speed), viewpoints (the start included), candidates,
// seeable_m2, seen_m2, seen_share, reached (1: seen_share >= share), cached, seconds. --tour-out
// writes the viewpoints in driving order (x,y [m], leg_m = geodesic length of the leg into it). The
// result is cached as DIR/oracle_<hash>.txt (+ .csv) with the hash over the world's YAML and image
// bytes, the mask, the start cell and every parameter.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "explorer_core/map_io.h"
#include "oracle_tour.h"
#include "seeable_area.h"
#include "tool_cli.h"

namespace
{
namespace sa = explorer_core::seeable;
namespace tool_cli = explorer_core::tool_cli;
using tool_cli::parseDouble;
using tool_cli::readFile;
namespace oc = explorer_core::oracle;

int usage(const char* why)
{
  std::fprintf(stderr,
               "oracle_tour: %s\nusage: oracle_tour WORLD.yaml X Y [--radius M] [--range M] [--fov DEG] [--step M] "
               "[--share S] [--speed M/S] [--mask SEEABLE.pgm] [--seeable-step M] [--cache DIR] "
               "[--tour-out FILE.csv]\n",
               why);
  return 2;
}

bool writeFile(const std::string& path, const std::string& text)
{
  // Under a temporary name and renamed: a concurrent reader never sees half a file.
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!(f << text))
      return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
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
  oc::Params p;
  double seeable_step = sa::Params().pose_step;
  std::string mask_file, cache_dir, tour_out;
  for (int i = 4; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      return usage((a + " needs a value").c_str());
    const char* v = argv[++i];
    auto num = [&](double& dst, double lo, double hi) { tool_cli::numberOption("oracle_tour", a, v, lo, hi, dst); };
    if (a == "--radius")
      num(p.robot_radius, 0.0, 10.0);
    else if (a == "--range")
      num(p.range, 0.01, 200.0);
    else if (a == "--fov")
      num(p.fov_deg, 1e-6, 360.0);
    else if (a == "--step")
      num(p.step, 1e-3, 10.0);
    else if (a == "--share")
      num(p.share, 1e-6, 1.0);
    else if (a == "--speed")
      num(p.speed, 1e-6, 100.0);
    else if (a == "--seeable-step")
      num(seeable_step, 1e-3, 10.0);
    else if (a == "--mask")
      mask_file = v;
    else if (a == "--cache")
      cache_dir = v;
    else if (a == "--tour-out")
      tour_out = v;
    else
      return usage(("unknown option " + a).c_str());
  }

  const auto t0 = std::chrono::steady_clock::now();
  explorer_core::LoadedMap world;
  std::string error;
  if (!explorer_core::loadMap(world_yaml, world, error))
  {
    std::fprintf(stderr, "oracle_tour: world: %s\n", error.c_str());
    return 1;
  }
  const auto& g = world.grid.geometry;
  sa::Component comp;
  if (!sa::reachableComponent(world.grid, x, y, p.robot_radius, comp, error))
  {
    std::fprintf(stderr, "oracle_tour: %s: %s\n", world_yaml.c_str(), error.c_str());
    return 1;
  }
  cv::Mat seeable;
  struct stat st;
  if (!mask_file.empty())
  {
    cv::Mat img = ::stat(mask_file.c_str(), &st) == 0 ? cv::imread(mask_file, cv::IMREAD_GRAYSCALE) : cv::Mat();
    if (img.empty() || img.rows != g.height || img.cols != g.width)
    {
      std::fprintf(stderr, "oracle_tour: --mask %s: not a %d x %d PGM\n", mask_file.c_str(), g.width, g.height);
      return 1;
    }
    cv::flip(img, seeable, 0);  // the image's top row is the largest y
  }
  else
  {
    sa::Params sp;
    sp.robot_radius = p.robot_radius;
    sp.range = p.range;
    sp.fov_deg = p.fov_deg;
    sp.pose_step = seeable_step;
    seeable = sa::seeableMask(world.grid, comp, sp, nullptr);
  }
  seeable = seeable > 0;

  std::string cache_base;
  if (!cache_dir.empty())
  {
    std::string yaml_bytes, image_bytes;
    if (!readFile(world_yaml, yaml_bytes) || !readFile(world.metadata.image_path, image_bytes))
    {
      std::fprintf(stderr, "oracle_tour: cannot read %s or its image %s\n", world_yaml.c_str(),
                   world.metadata.image_path.c_str());
      return 1;
    }
    const explorer_core::Cell sc = g.worldToCell(x, y);
    // Bump the version when the algorithm changes, so stale tours are not reused.
    const double key[] = { 2.0 /*version*/, static_cast<double>(sc.x), static_cast<double>(sc.y), p.robot_radius,
                           p.range, p.fov_deg, p.step, p.share, p.speed };
    uint64_t h = sa::fnv1a(yaml_bytes.data(), yaml_bytes.size());
    h = sa::fnv1a(image_bytes.data(), image_bytes.size(), h);
    const cv::Mat m = seeable.isContinuous() ? seeable : seeable.clone();
    h = sa::fnv1a(m.data, m.total(), h);
    h = sa::fnv1a(key, sizeof(key), h);
    char name[64];
    std::snprintf(name, sizeof(name), "/oracle_%016llx", static_cast<unsigned long long>(h));
    ::mkdir(cache_dir.c_str(), 0755);  // one level; the caller makes the parents
    cache_base = cache_dir + name;
  }

  std::string result, csv;
  bool cached = false;
  if (!cache_base.empty() && readFile(cache_base + ".txt", result) && readFile(cache_base + ".csv", csv))
    cached = true;
  else
  {
    oc::Tour tour;
    if (!oc::planTour(world.grid, comp, seeable, x, y, p, tour, error))
    {
      std::fprintf(stderr, "oracle_tour: %s: %s\n", world_yaml.c_str(), error.c_str());
      return 1;
    }
    const double cell_m2 = g.resolution * g.resolution;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream r;
    r.setf(std::ios::fixed);
    r.precision(3);
    r << "oracle_length_m=" << tour.length << "\noracle_time_s=" << tour.time << "\nviewpoints="
      << tour.viewpoints.size() << "\ncandidates=" << tour.candidates << "\nseeable_m2=" << tour.seeable * cell_m2
      << "\nseen_m2=" << tour.seen * cell_m2 << "\nseen_share=" << tour.share()
      << "\nreached=" << (tour.reached ? 1 : 0)
      << "\nscans=" << tour.scans << "\nviews_seconds=" << tour.views_seconds << "\nsearch_seconds="
      << tour.search_seconds << "\nplan_seconds=" << seconds << "\n";
    result = r.str();
    std::ostringstream c;
    c.setf(std::ios::fixed);
    c.precision(3);
    c << "x,y,leg_m\n";
    for (std::size_t i = 0; i < tour.viewpoints.size(); ++i)
      c << g.cellCenterX(tour.viewpoints[i].x) << "," << g.cellCenterY(tour.viewpoints[i].y) << ","
        << (i > 0 ? tour.legs[i - 1] : 0.0) << "\n";
    csv = c.str();
    if (!cache_base.empty() && !(writeFile(cache_base + ".csv", csv) && writeFile(cache_base + ".txt", result)))
      std::fprintf(stderr, "oracle_tour: could not write the cache files %s.{txt,csv}\n", cache_base.c_str());
  }
  if (!tour_out.empty() && !writeFile(tour_out, csv))
  {
    std::fprintf(stderr, "oracle_tour: could not write --tour-out %s\n", tour_out.c_str());
    return 1;
  }
  std::fputs(result.c_str(), stdout);
  std::printf("cached=%d\n", cached ? 1 : 0);
  if (!cache_base.empty())
    std::printf("cache_file=%s.txt\n", cache_base.c_str());
  std::printf("seconds=%.2f\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
