#include "explorer_core/map_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace explorer_core
{
namespace
{
std::string folderOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string baseNameOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

template <class T>
bool readScalar(const YAML::Node& root, const char* key, T& value, const std::string& file, std::string& error)
{
  const YAML::Node node = root[key];
  if (!node)
  {
    error = file + ": " + key + ": missing";
    return false;
  }
  try
  {
    value = node.as<T>();
  }
  catch (const YAML::Exception&)
  {
    error = file + ": " + key + ": cannot read '" + (node.IsScalar() ? node.Scalar() : std::string("<not a scalar>")) +
            "' as a value of that kind";
    return false;
  }
  return true;
}

/// Renames tmp over final, removing tmp on failure.
bool commitFile(const std::string& tmp, const std::string& final_path, std::string& error)
{
  if (std::rename(tmp.c_str(), final_path.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    error = final_path + ": cannot write (rename from " + tmp + " failed)";
    return false;
  }
  return true;
}
}  // namespace

bool loadMap(const std::string& yaml_path, LoadedMap& out, std::string& error)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(yaml_path);
  }
  catch (const YAML::BadFile&)
  {
    error = yaml_path + ": cannot open the file";
    return false;
  }
  catch (const YAML::Exception& e)
  {
    error = yaml_path + ": malformed YAML: " + e.what();
    return false;
  }
  if (!root.IsMap())
  {
    error = yaml_path + ": malformed map file: expected a YAML mapping of keys";
    return false;
  }

  MapMetadata meta;
  int negate = 0;
  if (!readScalar(root, "image", meta.image, yaml_path, error) ||
      !readScalar(root, "resolution", meta.resolution, yaml_path, error) ||
      !readScalar(root, "negate", negate, yaml_path, error) ||
      !readScalar(root, "occupied_thresh", meta.occupied_thresh, yaml_path, error) ||
      !readScalar(root, "free_thresh", meta.free_thresh, yaml_path, error))
    return false;
  meta.negate = negate != 0;
  if (!(meta.resolution > 0.0) || !std::isfinite(meta.resolution))
  {
    error = yaml_path + ": resolution: " + std::to_string(meta.resolution) + " is not a positive number";
    return false;
  }
  if (!(meta.free_thresh >= 0.0 && meta.free_thresh < meta.occupied_thresh && meta.occupied_thresh <= 1.0))
  {
    std::ostringstream s;
    s << yaml_path << ": occupied_thresh/free_thresh: " << meta.occupied_thresh << "/" << meta.free_thresh
      << " must satisfy 0 <= free_thresh < occupied_thresh <= 1";
    error = s.str();
    return false;
  }
  const YAML::Node origin = root["origin"];
  if (!origin)
  {
    error = yaml_path + ": origin: missing";
    return false;
  }
  if (!origin.IsSequence() || origin.size() != 3)
  {
    error = yaml_path + ": origin: expected [x, y, yaw]";
    return false;
  }
  try
  {
    for (int i = 0; i < 3; ++i)
      meta.origin[i] = origin[i].as<double>();
  }
  catch (const YAML::Exception&)
  {
    error = yaml_path + ": origin: expected three numbers [x, y, yaw]";
    return false;
  }
  if (!std::isfinite(meta.origin[0]) || !std::isfinite(meta.origin[1]) || !std::isfinite(meta.origin[2]))
  {
    error = yaml_path + ": origin: not finite";
    return false;
  }
  if (std::abs(meta.origin[2]) > 1e-9)
  {
    error = yaml_path + ": origin: yaw " + std::to_string(meta.origin[2]) +
            " is not supported (rotate the image instead; the grid is axis-aligned)";
    return false;
  }
  if (const YAML::Node mode = root["mode"])
  {
    const std::string m = mode.as<std::string>("");
    if (m == "trinary")
      meta.mode = MapMode::kTrinary;
    else if (m == "scale")
      meta.mode = MapMode::kScale;
    else if (m == "raw")
      meta.mode = MapMode::kRaw;
    else
    {
      error = yaml_path + ": mode: '" + m + "' is not one of trinary, scale, raw";
      return false;
    }
  }
  if (meta.image.empty())
  {
    error = yaml_path + ": image: empty";
    return false;
  }
  meta.image_path = meta.image[0] == '/' ? meta.image : folderOf(yaml_path) + "/" + meta.image;

  std::ifstream probe(meta.image_path);
  if (!probe.good())
  {
    error = yaml_path + ": image: cannot open '" + meta.image_path + "'";
    return false;
  }
  probe.close();
  cv::Mat img;
  try
  {
    img = cv::imread(meta.image_path, cv::IMREAD_UNCHANGED);
  }
  catch (const cv::Exception& e)
  {
    error = yaml_path + ": image: cannot decode '" + meta.image_path + "': " + e.what();
    return false;
  }
  if (img.empty())
  {
    error = yaml_path + ": image: cannot decode '" + meta.image_path + "' (not an image OpenCV can read)";
    return false;
  }
  if (img.depth() == CV_16U)
    img.convertTo(img, CV_8U, 1.0 / 257.0);
  if (img.depth() != CV_8U)
  {
    error = yaml_path + ": image: '" + meta.image_path + "' has an unsupported pixel depth";
    return false;
  }

  const int channels = img.channels();
  const bool has_alpha = channels == 4 || channels == 2;
  const int colour_channels = has_alpha ? channels - 1 : channels;
  GridGeometry g;
  g.width = img.cols;
  g.height = img.rows;
  g.resolution = meta.resolution;
  g.origin_x = meta.origin[0];
  g.origin_y = meta.origin[1];
  OccupancyGrid grid(g, kUnknown);
  for (int j = 0; j < img.rows; ++j)
  {
    const uint8_t* p = img.ptr<uint8_t>(j);
    int8_t* dst = grid.data.data() + g.index(0, g.height - 1 - j);
    for (int i = 0; i < img.cols; ++i, p += channels)
    {
      double sum = 0.0;
      for (int k = 0; k < colour_channels; ++k)
        sum += p[k];
      const double colour = sum / colour_channels;
      if (meta.mode == MapMode::kRaw)
      {
        dst[i] = static_cast<int8_t>(static_cast<int>(colour));
        continue;
      }
      const double alpha = has_alpha ? p[colour_channels] / 255.0 : 1.0;
      const double occ = meta.negate ? colour / 255.0 : (255.0 - colour) / 255.0;
      int value;
      if (occ > meta.occupied_thresh)
        value = kOccupied;
      else if (occ < meta.free_thresh)
        value = kFree;
      else if (meta.mode == MapMode::kTrinary || alpha < 1.0)
        value = kUnknown;
      else
        value = static_cast<int>(1 + 98 * (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh));
      dst[i] = static_cast<int8_t>(value);
    }
  }
  out.grid = std::move(grid);
  out.metadata = meta;
  return true;
}

bool saveMap(const OccupancyGrid& grid, const std::string& base, const OccupancyThresholds& thresholds,
             std::string& error)
{
  std::string why;
  if (!grid.valid(&why))
  {
    error = base + ": not saved: " + why;
    return false;
  }
  const GridGeometry& g = grid.geometry;
  const std::string pgm = base + ".pgm";
  const std::string yaml = base + ".yaml";
  const std::string pgm_tmp = pgm + ".tmp";
  const std::string yaml_tmp = yaml + ".tmp";

  {
    std::ofstream f(pgm_tmp, std::ios::binary);
    if (!f)
    {
      error = pgm + ": cannot open for writing";
      return false;
    }
    f << "P5\n# explorer map " << g.resolution << " m/pix\n" << g.width << " " << g.height << "\n255\n";
    std::vector<uint8_t> row(static_cast<std::size_t>(g.width));
    for (int y = g.height - 1; y >= 0; --y)
    {
      for (int x = 0; x < g.width; ++x)
      {
        const int8_t v = grid.at(x, y);
        row[x] = thresholds.isFree(v) ? 254 : (thresholds.isOccupied(v) ? 0 : 205);
      }
      f.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
    }
    if (!f.good())
    {
      f.close();
      std::remove(pgm_tmp.c_str());
      error = pgm + ": write failed";
      return false;
    }
  }
  {
    std::ofstream f(yaml_tmp);
    if (!f)
    {
      std::remove(pgm_tmp.c_str());
      error = yaml + ": cannot open for writing";
      return false;
    }
    f.precision(9);
    f << "image: " << baseNameOf(pgm) << "\n"
      << "resolution: " << g.resolution << "\n"
      << "origin: [" << g.origin_x << ", " << g.origin_y << ", 0.0]\n"
      << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    if (!f.good())
    {
      f.close();
      std::remove(pgm_tmp.c_str());
      std::remove(yaml_tmp.c_str());
      error = yaml + ": write failed";
      return false;
    }
  }
  return commitFile(pgm_tmp, pgm, error) && commitFile(yaml_tmp, yaml, error);
}

}  // namespace explorer_core
