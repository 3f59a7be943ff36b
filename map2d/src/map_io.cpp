#include "tmrrt/map2d/map_io.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tmrrt/cli/output.h"

namespace tmrrt::map2d {
namespace fs = std::filesystem;

MapFileError::MapFileError(const std::string& file, const std::string& field,
                           const std::string& message)
    : std::runtime_error(file + (field.empty() ? "" : ": field '" + field + "'") + ": " + message),
      file_(file),
      field_(field) {}

namespace {

double readNumber(const YAML::Node& root, const std::string& file, const std::string& key) {
  const YAML::Node n = root[key];
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw MapFileError(file, key, "must be a finite number");
    return v;
  } catch (const YAML::Exception&) {
    throw MapFileError(file, key, "must be a number, got '" + YAML::Dump(n) + "'");
  }
}

}  // namespace

MapMetadata readMapMetadata(const std::string& yaml_path) {
  std::error_code ec;
  if (fs::exists(yaml_path, ec) && !fs::is_regular_file(yaml_path, ec))
    throw MapFileError(yaml_path, "", "is not a regular file (a map is a map_server YAML file)");
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    throw MapFileError(yaml_path, "", "cannot open the file");
  } catch (const YAML::Exception& e) {
    throw MapFileError(yaml_path, "", std::string("is not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw MapFileError(yaml_path, "", "must be a YAML mapping of map_server keys");

  static const char* const kKnown[] = {"image",           "resolution",  "origin", "negate",
                                       "occupied_thresh", "free_thresh", "mode"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (const char* k : kKnown) known = known || key == k;
    if (!known) throw MapFileError(yaml_path, key, "is not a map_server key");
  }
  for (const char* required : {"image", "resolution", "origin"})
    if (!root[required]) throw MapFileError(yaml_path, required, "is missing");

  MapMetadata m;
  try {
    m.image = root["image"].as<std::string>();
  } catch (const YAML::Exception&) {
    throw MapFileError(yaml_path, "image", "must be a file name");
  }
  if (m.image.empty()) throw MapFileError(yaml_path, "image", "is empty");

  m.resolution = readNumber(root, yaml_path, "resolution");
  if (m.resolution <= 0.) throw MapFileError(yaml_path, "resolution", "must be > 0");

  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() != 3)
    throw MapFileError(yaml_path, "origin", "must be a list [x, y, yaw]");
  double o[3];
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      o[i] = origin[i].as<double>();
    } catch (const YAML::Exception&) {
      throw MapFileError(yaml_path, "origin", "element " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(o[i]))
      throw MapFileError(yaml_path, "origin", "element " + std::to_string(i) + " is not finite");
  }
  m.origin_x = o[0];
  m.origin_y = o[1];
  m.origin_yaw = o[2];

  if (root["negate"]) {
    const double n = readNumber(root, yaml_path, "negate");
    if (n != 0. && n != 1.) throw MapFileError(yaml_path, "negate", "must be 0 or 1");
    m.negate = n == 1.;
  }
  if (root["occupied_thresh"]) m.occupied_thresh = readNumber(root, yaml_path, "occupied_thresh");
  if (root["free_thresh"]) m.free_thresh = readNumber(root, yaml_path, "free_thresh");
  if (m.occupied_thresh < 0. || m.occupied_thresh > 1.)
    throw MapFileError(yaml_path, "occupied_thresh", "must be in [0, 1]");
  if (m.free_thresh < 0. || m.free_thresh > 1.)
    throw MapFileError(yaml_path, "free_thresh", "must be in [0, 1]");
  if (m.free_thresh >= m.occupied_thresh)
    throw MapFileError(yaml_path, "free_thresh", "must be below occupied_thresh");

  if (root["mode"]) {
    std::string mode;
    try {
      mode = root["mode"].as<std::string>();
    } catch (const YAML::Exception&) {
      throw MapFileError(yaml_path, "mode", "must be trinary, scale or raw");
    }
    if (mode == "trinary")
      m.mode = MapMode::Trinary;
    else if (mode == "scale")
      m.mode = MapMode::Scale;
    else if (mode == "raw")
      m.mode = MapMode::Raw;
    else
      throw MapFileError(yaml_path, "mode", "must be trinary, scale or raw, got '" + mode + "'");
  }
  return m;
}

Map2D loadMap(const std::string& yaml_path) {
  const MapMetadata m = readMapMetadata(yaml_path);
  if (std::abs(m.origin_yaw) > 1e-9)
    throw MapFileError(yaml_path, "origin",
                       "yaw must be 0 (rotated map origins are not supported)");

  fs::path image_path(m.image);
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  if (!fs::exists(image_path))
    throw MapFileError(yaml_path, "image", "file '" + image_path.string() + "' does not exist");
  std::error_code ec;
  if (!fs::is_regular_file(image_path, ec))
    throw MapFileError(yaml_path, "image", "'" + image_path.string() + "' is not a regular file");
  const cv::Mat img = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  if (img.empty())
    throw MapFileError(image_path.string(), "", "cannot be decoded as an image (PGM, PNG, BMP)");
  if (img.depth() != CV_8U)
    throw MapFileError(image_path.string(), "", "must have 8 bits per channel");

  GridInfo info{img.cols, img.rows, m.resolution, m.origin_x, m.origin_y};
  try {
    info.validate(yaml_path);
  } catch (const std::invalid_argument& e) {
    throw MapFileError(yaml_path, "", e.what());
  }
  if (info.width == 0 || info.height == 0)
    throw MapFileError(image_path.string(), "", "image is empty");

  const int channels = img.channels();
  const bool has_alpha = channels == 2 || channels == 4;
  const int colour_channels = has_alpha ? channels - 1 : channels;
  std::vector<std::int8_t> grid(static_cast<std::size_t>(info.width) * info.height);
  for (int row = 0; row < img.rows; ++row) {
    const std::uint8_t* p = img.ptr<std::uint8_t>(row);
    const int y = img.rows - 1 - row;  // image row 0 is the top of the map
    for (int x = 0; x < img.cols; ++x, p += channels) {
      double sum = 0.;
      for (int c = 0; c < colour_channels; ++c) sum += p[c];
      const double value = sum / colour_channels;
      std::int8_t out;
      if (m.mode == MapMode::Raw) {
        // Raw: the pixel is the OccupancyGrid value itself; > 100 (e.g. 255) is unknown.
        if (value > 100.)
          out = -1;
        else if (value >= m.occupied_thresh * 100.)
          out = 100;
        else if (value <= m.free_thresh * 100.)
          out = 0;
        else
          out = -1;
      } else {
        const double occ = m.negate ? value / 255. : (255. - value) / 255.;
        if (has_alpha && m.mode == MapMode::Scale && p[channels - 1] < 255)
          out = -1;
        else if (occ > m.occupied_thresh)
          out = 100;
        else if (occ < m.free_thresh)
          out = 0;
        else
          out = -1;
      }
      grid[static_cast<std::size_t>(y) * info.width + x] = out;
    }
  }
  Map2D map(info);
  map.assign(grid, 100, 0);
  return map;
}

void saveMap(const Map2D& map, const std::string& base_path) {
  const fs::path base(base_path);
  const fs::path pgm = fs::path(base_path + ".pgm");
  const fs::path yaml = fs::path(base_path + ".yaml");
  cv::Mat img(map.height(), map.width(), CV_8UC1);
  for (int y = 0; y < map.height(); ++y) {
    std::uint8_t* p = img.ptr<std::uint8_t>(map.height() - 1 - y);
    for (int x = 0; x < map.width(); ++x) {
      const Cell c = map.cellUnchecked(x, y);
      p[x] = c == Cell::Occupied ? 0 : c == Cell::Free ? 254 : 205;
    }
  }
  if (map.empty()) throw MapFileError(pgm.string(), "", "cannot save an empty map");
  // Both files under temporary names first, the YAML (which names the image) last: a failed write
  // leaves neither a half-written image nor a YAML pointing at one.
  const std::string tmp = cli::temporaryPath(pgm.string());
  bool written = false;
  try {
    written = cv::imwrite(tmp, img);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) {
    cli::discardFile(tmp);
    throw MapFileError(pgm.string(), "", "cannot be written");
  }
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(17);
  out << "image: " << pgm.filename().string() << "\n"
      << "resolution: " << map.resolution() << "\n"
      << "origin: [" << map.origin().x() << ", " << map.origin().y() << ", 0.0]\n"
      << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
  try {
    cli::commitFile(tmp, pgm.string());
    cli::writeFileAtomically(yaml.string(), out.str());
  } catch (const std::runtime_error& e) {
    throw MapFileError(yaml.string(), "", std::string("cannot be written (") + e.what() + ")");
  }
}

Map2D fromOccupancyGrid(const GridInfo& info, const std::vector<std::int8_t>& data,
                        int occupied_threshold, int free_threshold) {
  info.validate("OccupancyGrid");
  const std::size_t expected = static_cast<std::size_t>(info.width) * info.height;
  if (data.size() != expected)
    throw std::invalid_argument("OccupancyGrid: data has " + std::to_string(data.size()) +
                                " values, info.width * info.height is " + std::to_string(expected));
  if (occupied_threshold <= free_threshold || free_threshold < 0 || occupied_threshold > 100)
    throw std::invalid_argument(
        "OccupancyGrid: thresholds must satisfy 0 <= free < occupied <= 100");
  Map2D map(info);
  map.assign(data, occupied_threshold, free_threshold);
  return map;
}

std::vector<std::int8_t> toOccupancyGrid(const Map2D& map) {
  return map.raster();
}

}  // namespace tmrrt::map2d
