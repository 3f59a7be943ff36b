// Reading and writing maps: the map_server format (YAML + PGM/PNG) and the int8 layout of
// nav_msgs/OccupancyGrid. No ROS header: the OccupancyGrid layout is passed as plain fields.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::map2d {

/// Error in a map file: names the file and, where there is one, the field.
class MapFileError : public std::runtime_error {
 public:
  MapFileError(const std::string& file, const std::string& field, const std::string& message);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  std::string field_;
};

/// map_server's interpretation modes of the image.
enum class MapMode { Trinary, Scale, Raw };

/// The contents of a map_server YAML file.
struct MapMetadata {
  std::string image;        ///< image path as written in the YAML (relative to the YAML)
  double resolution{0.05};  ///< [m/cell]
  double origin_x{0.}, origin_y{0.}, origin_yaw{0.};  ///< [m], [m], [rad]
  bool negate{false};
  double occupied_thresh{0.65};  ///< probability above which a cell is occupied
  double free_thresh{0.196};     ///< probability below which a cell is free
  MapMode mode{MapMode::Trinary};
};

/// Parse a map_server YAML file (does not read the image). Throws MapFileError.
MapMetadata readMapMetadata(const std::string& yaml_path);

/// Load a map_server map (YAML + PGM/PNG/BMP image). Throws MapFileError naming the file and field
/// on a malformed, missing or inconsistent file. Origin yaw must be 0 (the shared map type has no
/// rotated origin). In Scale and Raw mode the occupancy values are thresholded to three states with
/// occupied_thresh / free_thresh, as a consumer of the trinary map would.
Map2D loadMap(const std::string& yaml_path);

/// Save as map_server trinary files `<base>.yaml` and `<base>.pgm` (map_saver's values: 0 occupied,
/// 254 free, 205 unknown). Throws MapFileError when a file cannot be written.
void saveMap(const Map2D& map, const std::string& base_path);

/// From the int8 data of a nav_msgs/OccupancyGrid (-1 unknown, 0..100 occupancy). Values >=
/// `occupied_threshold` are occupied, <= `free_threshold` free, others unknown. Throws
/// std::invalid_argument naming the field on a bad geometry or a data size != width * height.
Map2D fromOccupancyGrid(const GridInfo& info, const std::vector<std::int8_t>& data,
                        int occupied_threshold = 65, int free_threshold = 19);

/// To the int8 data of a nav_msgs/OccupancyGrid (-1 / 0 / 100), row-major from the bottom row.
std::vector<std::int8_t> toOccupancyGrid(const Map2D& map);

}  // namespace tmrrt::map2d
