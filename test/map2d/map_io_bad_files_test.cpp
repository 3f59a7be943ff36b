// Map I/O on good and bad files, field by field; OccupancyGrid conversion; transforms at the edges.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tmrrt/map2d/map_io.h"

namespace tmrrt::map2d {
namespace {

namespace fs = std::filesystem;

/// A fresh temporary directory per test, removed afterwards.
class MapIoFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("tmrrt_map_io_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 4 x 3 image: row 0 (top) = free free occupied unknown, row 1 = all free, row 2 = occupied.
    cv::Mat img(3, 4, CV_8UC1, cv::Scalar(254));
    img.at<std::uint8_t>(0, 2) = 0;
    img.at<std::uint8_t>(0, 3) = 205;
    img.row(2).setTo(0);
    cv::imwrite((dir_ / "m.pgm").string(), img);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string yaml(const std::string& extra_or_replaced, bool with_defaults = true) {
    std::string text = extra_or_replaced;
    if (with_defaults) text = "image: m.pgm\nresolution: 0.5\norigin: [1.0, -2.0, 0.0]\n" + text;
    return write("m.yaml", text);
  }
  /// The field named by the MapFileError of loading `path` ("<no error>" if none).
  static std::string errorField(const std::string& path) {
    try {
      loadMap(path);
    } catch (const MapFileError& e) {
      EXPECT_NE(std::string(e.what()).find(e.file()), std::string::npos) << e.what();
      return e.field().empty() ? "<file>" : e.field();
    }
    return "<no error>";
  }

  fs::path dir_;
};

TEST_F(MapIoFiles, GoodFileLoadsWithTheRightCells) {
  const Map2D map = loadMap(yaml(""));
  ASSERT_EQ(map.width(), 4);
  ASSERT_EQ(map.height(), 3);
  EXPECT_DOUBLE_EQ(map.resolution(), 0.5);
  EXPECT_DOUBLE_EQ(map.origin().x(), 1.0);
  EXPECT_DOUBLE_EQ(map.origin().y(), -2.0);
  // Image row 0 is the top row y = 2.
  EXPECT_EQ(map.at(0, 2), Cell::Free);
  EXPECT_EQ(map.at(2, 2), Cell::Occupied);
  EXPECT_EQ(map.at(3, 2), Cell::Unknown);
  EXPECT_EQ(map.at(1, 1), Cell::Free);
  EXPECT_EQ(map.at(0, 0), Cell::Occupied);
  EXPECT_TRUE(map.treeAndRasterAgree());
}

TEST_F(MapIoFiles, EachBadFieldIsNamed) {
  const std::string base_res = "image: m.pgm\norigin: [0, 0, 0]\n";
  const std::string base_org = "image: m.pgm\nresolution: 0.1\n";
  EXPECT_EQ(errorField(yaml("resolution: 0.1\norigin: [0, 0, 0]\n", false)), "image");
  EXPECT_EQ(errorField(yaml("image: ''\nresolution: 0.1\norigin: [0, 0, 0]\n", false)), "image");
  EXPECT_EQ(errorField(yaml("image: [a, b]\nresolution: 0.1\norigin: [0, 0, 0]\n", false)),
            "image");
  EXPECT_EQ(errorField(yaml(base_org, false)), "origin");
  EXPECT_EQ(errorField(yaml(base_res, false)), "resolution");
  EXPECT_EQ(errorField(yaml(base_res + "resolution: 0\n", false)), "resolution");
  EXPECT_EQ(errorField(yaml(base_res + "resolution: -0.05\n", false)), "resolution");
  EXPECT_EQ(errorField(yaml(base_res + "resolution: abc\n", false)), "resolution");
  EXPECT_EQ(errorField(yaml(base_res + "resolution: .nan\n", false)), "resolution");
  EXPECT_EQ(errorField(yaml(base_res + "resolution: .inf\n", false)), "resolution");
  EXPECT_EQ(errorField(yaml(base_org + "origin: 3\n", false)), "origin");
  EXPECT_EQ(errorField(yaml(base_org + "origin: [1, 2]\n", false)), "origin");
  EXPECT_EQ(errorField(yaml(base_org + "origin: [1, 2, 0, 4]\n", false)), "origin");
  EXPECT_EQ(errorField(yaml(base_org + "origin: {x: 1}\n", false)), "origin");
  EXPECT_EQ(errorField(yaml(base_org + "origin: [1, .nan, 0]\n", false)), "origin");
  EXPECT_EQ(errorField(yaml(base_org + "origin: [.inf, 0, 0]\n", false)), "origin");
  EXPECT_EQ(errorField(yaml(base_org + "origin: [1, x, 0]\n", false)), "origin");
  EXPECT_EQ(errorField(yaml(base_org + "origin: [0, 0, 0.5]\n", false)), "origin");  // yaw != 0
  EXPECT_EQ(errorField(yaml(base_org + "origin: [1e9, 0, 0]\n", false)), "<file>");  // key space
  EXPECT_EQ(errorField(yaml("negate: 2\n")), "negate");
  EXPECT_EQ(errorField(yaml("negate: yes\n")), "negate");
  EXPECT_EQ(errorField(yaml("occupied_thresh: 1.5\n")), "occupied_thresh");
  EXPECT_EQ(errorField(yaml("occupied_thresh: -0.1\n")), "occupied_thresh");
  EXPECT_EQ(errorField(yaml("occupied_thresh: high\n")), "occupied_thresh");
  EXPECT_EQ(errorField(yaml("free_thresh: -0.1\n")), "free_thresh");
  EXPECT_EQ(errorField(yaml("free_thresh: 0.7\noccupied_thresh: 0.6\n")), "free_thresh");
  EXPECT_EQ(errorField(yaml("free_thresh: 0.5\noccupied_thresh: 0.5\n")), "free_thresh");
  EXPECT_EQ(errorField(yaml("mode: fancy\n")), "mode");
  EXPECT_EQ(errorField(yaml("mode: [trinary]\n")), "mode");
  EXPECT_EQ(errorField(yaml("colour: red\n")), "colour");  // unknown key
  EXPECT_EQ(errorField(yaml("negate: 0\nmode: trinary\n")), "<no error>");
}

TEST_F(MapIoFiles, MissingAndBrokenFilesNameTheFile) {
  // Missing YAML file.
  try {
    loadMap((dir_ / "nope.yaml").string());
    FAIL() << "no error";
  } catch (const MapFileError& e) {
    EXPECT_EQ(e.file(), (dir_ / "nope.yaml").string());
  }
  // Missing image file: the YAML's field 'image' is named, with the image path.
  const std::string missing_image =
      write("mi.yaml", "image: gone.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  try {
    loadMap(missing_image);
    FAIL() << "no error";
  } catch (const MapFileError& e) {
    EXPECT_EQ(e.field(), "image");
    EXPECT_NE(std::string(e.what()).find("gone.pgm"), std::string::npos) << e.what();
  }
  // Undecodable image: the image file is named.
  write("junk.pgm", "this is not an image");
  const std::string junk =
      write("junk.yaml", "image: junk.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  try {
    loadMap(junk);
    FAIL() << "no error";
  } catch (const MapFileError& e) {
    EXPECT_NE(e.file().find("junk.pgm"), std::string::npos) << e.what();
  }
  // Empty YAML, non-mapping YAML, invalid YAML.
  EXPECT_EQ(errorField(write("empty.yaml", "")), "<file>");
  EXPECT_EQ(errorField(write("list.yaml", "- a\n- b\n")), "<file>");
  EXPECT_EQ(errorField(write("scalar.yaml", "42\n")), "<file>");
  EXPECT_EQ(errorField(write("bad.yaml", "image: [unclosed\n")), "<file>");
}

TEST_F(MapIoFiles, NegateAndThresholdsChangeTheCells) {
  // negate: dark is free. The 254 cells become occupied, the 0 cells free.
  const Map2D neg = loadMap(yaml("negate: 1\n"));
  EXPECT_EQ(neg.at(0, 2), Cell::Occupied);
  EXPECT_EQ(neg.at(2, 2), Cell::Free);
  // 205 is p = 0.196: unknown with the defaults, free with free_thresh 0.3.
  EXPECT_EQ(loadMap(yaml("")).at(3, 2), Cell::Unknown);
  EXPECT_EQ(loadMap(yaml("free_thresh: 0.3\n")).at(3, 2), Cell::Free);
  EXPECT_EQ(loadMap(yaml("occupied_thresh: 0.15\nfree_thresh: 0.1\n")).at(3, 2), Cell::Occupied);
}

TEST_F(MapIoFiles, RawModeReadsOccupancyValues) {
  cv::Mat img(1, 4, CV_8UC1);
  img.at<std::uint8_t>(0, 0) = 0;    // free
  img.at<std::uint8_t>(0, 1) = 100;  // occupied
  img.at<std::uint8_t>(0, 2) = 50;   // between the thresholds: unknown
  img.at<std::uint8_t>(0, 3) = 255;  // > 100: unknown
  cv::imwrite((dir_ / "raw.png").string(), img);
  const Map2D map =
      loadMap(write("raw.yaml", "image: raw.png\nresolution: 0.1\norigin: [0, 0, 0]\nmode: raw\n"));
  EXPECT_EQ(map.at(0, 0), Cell::Free);
  EXPECT_EQ(map.at(1, 0), Cell::Occupied);
  EXPECT_EQ(map.at(2, 0), Cell::Unknown);
  EXPECT_EQ(map.at(3, 0), Cell::Unknown);
}

TEST_F(MapIoFiles, SaveLoadRoundTrip) {
  Map2D map(GridInfo{7, 5, 0.05, -1.25, 3.5});
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      map.set(x, y, static_cast<Cell>((x + 2 * y) % 3 == 0 ? 0 : (x + y) % 3 == 1 ? 100 : -1));
  saveMap(map, (dir_ / "rt").string());
  const Map2D back = loadMap((dir_ / "rt.yaml").string());
  ASSERT_EQ(back.width(), 7);
  ASSERT_EQ(back.height(), 5);
  EXPECT_DOUBLE_EQ(back.resolution(), 0.05);
  EXPECT_DOUBLE_EQ(back.origin().x(), -1.25);
  EXPECT_DOUBLE_EQ(back.origin().y(), 3.5);
  EXPECT_EQ(back.raster(), map.raster());
  EXPECT_TRUE(back.treeAndRasterAgree());
  // Saving into a missing directory or an empty map is an error naming the file.
  EXPECT_THROW(saveMap(map, (dir_ / "no" / "such" / "dir" / "m").string()), MapFileError);
  EXPECT_THROW(saveMap(Map2D(), (dir_ / "empty").string()), MapFileError);
}

TEST_F(MapIoFiles, AFailedSaveLeavesNoFileBehind) {
  const Map2D map(GridInfo{7, 5, 0.05, 0., 0.});
  fs::create_directories(dir_ / "taken.pgm");  // the image's name is a folder: the rename fails
  EXPECT_THROW(saveMap(map, (dir_ / "taken").string()), MapFileError);
  EXPECT_FALSE(fs::exists(dir_ / "taken.yaml"));  // no YAML naming an image that is not there
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().rfind(".tmp", 0), std::string::npos)
        << "left behind: " << e.path();
}

TEST(MapIoGrid, OccupancyGridConversion) {
  const GridInfo info{3, 2, 0.1, 0.0, 0.0};
  const std::vector<std::int8_t> data{-1, 0, 100, 19, 20, 65};
  const Map2D map = fromOccupancyGrid(info, data);
  EXPECT_EQ(map.at(0, 0), Cell::Unknown);
  EXPECT_EQ(map.at(1, 0), Cell::Free);
  EXPECT_EQ(map.at(2, 0), Cell::Occupied);
  EXPECT_EQ(map.at(0, 1), Cell::Free);      // 19 <= free threshold
  EXPECT_EQ(map.at(1, 1), Cell::Unknown);   // between
  EXPECT_EQ(map.at(2, 1), Cell::Occupied);  // 65 >= occupied threshold
  EXPECT_EQ(toOccupancyGrid(map), (std::vector<std::int8_t>{-1, 0, 100, 0, -1, 100}));
  const Map2D strict = fromOccupancyGrid(info, data, 100, 0);
  EXPECT_EQ(strict.at(0, 1), Cell::Unknown);
  EXPECT_EQ(strict.at(2, 1), Cell::Unknown);
  // Wrong data size and bad thresholds name the field.
  auto what = [&](const std::vector<std::int8_t>& d, int occ, int fr, const GridInfo& g) {
    try {
      fromOccupancyGrid(g, d, occ, fr);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(what({0, 0, 0}, 65, 19, info).find("data"), std::string::npos);
  EXPECT_NE(what(std::vector<std::int8_t>(7, 0), 65, 19, info).find("data"), std::string::npos);
  EXPECT_NE(what(data, 20, 20, info).find("threshold"), std::string::npos);
  EXPECT_NE(what(data, 65, -1, info).find("threshold"), std::string::npos);
  EXPECT_NE(what(data, 101, 19, info).find("threshold"), std::string::npos);
  EXPECT_NE(what(data, 65, 19, GridInfo{3, 2, 0., 0., 0.}).find("resolution"), std::string::npos);
}

TEST(MapIoGrid, TransformsAtTheEdges) {
  // Negative origin not a multiple of the resolution.
  const Map2D map(GridInfo{5, 4, 0.25, -0.6, -1.1});
  const double x_end = -0.6 + 5 * 0.25, y_end = -1.1 + 4 * 0.25;
  ASSERT_TRUE(map.worldToCell(-0.6, -1.1).has_value());
  EXPECT_EQ(*map.worldToCell(-0.6, -1.1), (CellIndex{0, 0}));
  // Just inside the far corner (1e-9 m: one ulp inside can round onto the edge).
  const auto far = map.worldToCell(x_end - 1e-9, y_end - 1e-9);
  ASSERT_TRUE(far.has_value());
  EXPECT_EQ(*far, (CellIndex{4, 3}));
  EXPECT_FALSE(map.worldToCell(x_end, -1.0).has_value());
  EXPECT_FALSE(map.worldToCell(-0.5, y_end).has_value());
  EXPECT_FALSE(map.worldToCell(std::nextafter(-0.6, -1e9), -1.0).has_value());
  // Exactly on an inner grid line: the upper cell (floor semantics).
  ASSERT_TRUE(map.worldToCell(-0.6 + 0.25, -1.1 + 0.5).has_value());
  EXPECT_EQ(*map.worldToCell(-0.6 + 0.25, -1.1 + 0.5), (CellIndex{1, 2}));
  // Unchecked: floor outside the map too.
  EXPECT_EQ(map.worldToCellUnchecked(-0.61, -1.11), (CellIndex{-1, -1}));
  EXPECT_EQ(map.worldToCellUnchecked(x_end + 0.01, y_end), (CellIndex{5, 4}));
  // Cell centres of the corner cells and of cells outside the map.
  EXPECT_NEAR(map.cellToWorld(0, 0).x(), -0.475, 1e-12);
  EXPECT_NEAR(map.cellToWorld(4, 3).y(), -1.1 + 3.5 * 0.25, 1e-12);
  EXPECT_NEAR(map.cellToWorld(-1, 0).x(), -0.725, 1e-12);
  EXPECT_EQ(map.get(-1, 0), Cell::Unknown);
  EXPECT_EQ(map.get(5, 3), Cell::Unknown);
  EXPECT_THROW(map.at(5, 3), std::out_of_range);
  EXPECT_THROW(map.at(0, 4), std::out_of_range);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(map.worldToCell(-inf, 0).has_value());
  EXPECT_FALSE(map.worldToCell(1e300, 1e300).has_value());
}

TEST_F(MapIoFiles, AFolderIsNotAMapFile) {
  // Was "basic_filebuf::underflow ... Is a directory".
  fs::create_directories(dir_ / "maps.yaml");
  try {
    loadMap((dir_ / "maps.yaml").string());
    ADD_FAILURE() << "loaded a folder";
  } catch (const MapFileError& e) {
    EXPECT_EQ(e.file(), (dir_ / "maps.yaml").string());
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  fs::create_directories(dir_ / "img.pgm");
  EXPECT_EQ(errorField(yaml("image: img.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n", false)),
            "image");
}

}  // namespace
}  // namespace tmrrt::map2d
