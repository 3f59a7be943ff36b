// make_maps: draws the bundled simulation maps map_a, map_b, map_c (0.05 m) deterministically and
// writes <out>/<name>.pgm/.yaml (map_server trinary) plus <name>.starts.yaml ("close", "far").
//
// A map is a list of free rectangles (rooms, corridors, doors) and occupied rectangles (furniture)
// in metres; cells within `wall` of free space become walls, everything else stays unknown.
// Usage: make_maps [out_dir]   (default: <source>/maps)
//
// With --layout it draws a generated building instead (tmrrt/sim/layout_generator.h):
//   make_maps --layout KIND --seed N --out DIR [--area M2] [--resolution R] [--scan-style] ...
// writes DIR/NAME.yaml, NAME.pgm and NAME.starts.yaml; a bad argument exits with 2.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "tmrrt/cli/args.h"
#include "tmrrt/cli/output.h"
#include "tmrrt/map2d/map2d.h"
#include "tmrrt/map2d/map_io.h"
#include "tmrrt/sim/layout_generator.h"

namespace {

using tmrrt::map2d::Cell;
using tmrrt::map2d::GridInfo;
using tmrrt::map2d::Map2D;

struct Rect {
  double x0, y0, x1, y1;  // [m]
};
struct Start {
  double x, y, yaw;  // [m], [m], [rad]
};
struct MapSpec {
  std::string name;
  double width, height;  // [m]
  std::vector<Rect> free;
  std::vector<Rect> furniture;
  std::vector<Start> close, far;
  double res{0.05};  // [m/cell]
};

constexpr double kWall = 0.10;  // wall thickness [m]
constexpr double kPi = 3.14159265358979323846;

Map2D draw(const MapSpec& s) {
  const double kRes = s.res;
  GridInfo info;
  info.width = static_cast<int>(std::lround(s.width / kRes));
  info.height = static_cast<int>(std::lround(s.height / kRes));
  info.resolution = kRes;
  Map2D m(info, Cell::Unknown);
  std::vector<std::int8_t> g(static_cast<std::size_t>(info.width) * info.height, -1);
  auto paint = [&](const Rect& r, std::int8_t v) {
    const int x0 = static_cast<int>(std::lround(r.x0 / kRes)),
              x1 = static_cast<int>(std::lround(r.x1 / kRes));
    const int y0 = static_cast<int>(std::lround(r.y0 / kRes)),
              y1 = static_cast<int>(std::lround(r.y1 / kRes));
    for (int y = std::max(0, y0); y < std::min(info.height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(info.width, x1); ++x)
        g[static_cast<std::size_t>(y) * info.width + x] = v;
  };
  for (const auto& r : s.free) paint(r, 0);
  for (const auto& r : s.furniture) paint(r, 100);
  const int k = static_cast<int>(std::lround(kWall / kRes));
  std::vector<std::int8_t> out = g;
  for (int y = 0; y < info.height; ++y)
    for (int x = 0; x < info.width; ++x) {
      if (g[static_cast<std::size_t>(y) * info.width + x] != -1) continue;
      bool near_free = false;
      for (int dy = -k; dy <= k && !near_free; ++dy)
        for (int dx = -k; dx <= k && !near_free; ++dx) {
          const int nx = x + dx, ny = y + dy;
          near_free = nx >= 0 && ny >= 0 && nx < info.width && ny < info.height &&
                      g[static_cast<std::size_t>(ny) * info.width + nx] == 0;
        }
      if (near_free) out[static_cast<std::size_t>(y) * info.width + x] = 100;
    }
  // The outermost ring is always wall or unknown, never free.
  for (int x = 0; x < info.width; ++x)
    for (int y : {0, info.height - 1})
      if (out[static_cast<std::size_t>(y) * info.width + x] == 0)
        out[static_cast<std::size_t>(y) * info.width + x] = 100;
  for (int y = 0; y < info.height; ++y)
    for (int x : {0, info.width - 1})
      if (out[static_cast<std::size_t>(y) * info.width + x] == 0)
        out[static_cast<std::size_t>(y) * info.width + x] = 100;
  m.assign(out);
  return m;
}

/// map_a: 10 x 12 m, three corridors (west, east, north) meeting at a junction, rooms at the ends.
MapSpec mapA() {
  MapSpec s{"map_a", 10., 12., {}, {}, {}, {}};
  s.free = {
      {0.5, 4.0, 9.5, 5.6},   // west-east corridor through the junction
      {4.2, 5.6, 5.8, 11.5},  // north corridor
      {0.5, 8.0, 3.5, 11.5},  // north-west room
      {3.5, 9.5, 4.2, 10.4},  //   its door
      {6.5, 7.0, 9.5, 11.5},  // north-east room
      {5.8, 8.0, 6.5, 8.9},   //   its door
      {0.5, 0.5, 4.5, 3.4},   // south-west room
      {2.0, 3.4, 2.9, 4.0},   //   its door
      {6.0, 0.5, 9.5, 3.4},   // south-east room
      {7.5, 3.4, 8.4, 4.0},   //   its door
  };
  s.furniture = {{1.5, 1.4, 2.5, 2.2}, {7.6, 9.0, 8.4, 9.8}};
  s.close = {{5.0, 4.8, kPi / 2}, {2.95, 4.8, kPi}, {7.05, 4.8, 0.}};
  s.far = {{1.2, 4.8, 0.}, {8.8, 4.8, kPi}, {5.0, 10.8, -kPi / 2}};
  return s;
}

/// map_b: 17.5 x 21.5 m, a long north-south corridor with rooms on both sides and a long dead end.
MapSpec mapB() {
  MapSpec s{"map_b", 17.5, 21.5, {}, {}, {}, {}};
  s.free = {
      {8.0, 1.0, 9.6, 20.5},                           // long corridor
      {9.6, 17.0, 16.8, 18.2},                         // long dead end to the east
      {0.7, 1.0, 7.3, 5.5},     {7.3, 3.0, 8.0, 3.9},  // west rooms and doors
      {0.7, 6.2, 7.3, 10.5},    {7.3, 8.0, 8.0, 8.9},
      {0.7, 11.2, 7.3, 15.5},   {7.3, 13.0, 8.0, 13.9},
      {0.7, 16.2, 5.0, 20.5},   {5.0, 18.0, 8.0, 18.9},  // north-west room and its passage
      {10.3, 1.0, 16.8, 6.5},   {9.6, 3.0, 10.3, 3.9},   // east rooms and doors
      {10.3, 7.2, 16.8, 12.0},  {9.6, 9.0, 10.3, 9.9},
      {10.3, 12.7, 16.8, 16.3}, {9.6, 14.0, 10.3, 14.9},
      {3.5, 5.5, 4.4, 6.2},  // a door between the first two west rooms
  };
  s.furniture = {{3.0, 2.5, 4.2, 3.5},
                 {12.5, 9.0, 14.0, 10.0},
                 {2.0, 12.5, 3.0, 14.0},
                 {14.5, 2.0, 15.5, 3.0},
                 {12.0, 14.0, 13.0, 15.0}};
  s.close = {{8.8, 1.8, kPi / 2}, {8.8, 3.85, kPi / 2}, {8.8, 5.9, kPi / 2}};
  s.far = {{3.5, 4.5, 0.}, {13.5, 4.0, kPi}, {8.8, 19.5, -kPi / 2}};
  return s;
}

/// map_c: 25 x 54 m (1350 m^2), a central spine corridor, two cross corridors and rows of rooms.
MapSpec mapC() {
  MapSpec s{"map_c", 25., 54., {}, {}, {}, {}};
  s.free = {{11.0, 1.0, 13.0, 53.0}, {1.0, 13.5, 24.0, 15.5}, {1.0, 40.0, 24.0, 42.0}};
  unsigned lcg = 12345u;  // deterministic furniture placement
  auto rnd = [&lcg]() {
    lcg = lcg * 1103515245u + 12345u;
    return static_cast<double>((lcg >> 8) & 0xffff) / 65536.;
  };
  for (double y = 1.0; y + 5.0 <= 53.0; y += 5.6) {
    if ((y < 15.5 && y + 5.0 > 13.5) || (y < 42.0 && y + 5.0 > 40.0)) continue;
    s.free.push_back({1.0, y, 10.3, y + 5.0});  // west room
    s.free.push_back({10.3, y + 2.0, 11.0, y + 2.9});
    s.free.push_back({13.7, y, 24.0, y + 5.0});  // east room
    s.free.push_back({13.0, y + 2.6, 13.7, y + 3.5});
    for (double x0 : {1.0, 13.7}) {
      const double fx = x0 + 1.5 + rnd() * 6.0, fy = y + 1.2 + rnd() * 2.2;
      s.furniture.push_back({fx, fy, fx + 1.0 + rnd() * 0.8, fy + 0.6 + rnd() * 0.6});
    }
  }
  s.close = {{12.0, 14.5, 0.}, {9.95, 14.5, kPi}, {14.05, 14.5, 0.}};
  s.far = {{12.0, 2.0, kPi / 2}, {12.0, 52.0, -kPi / 2}, {2.0, 41.0, 0.}};
  return s;
}

/// office_<side>: a square side x side m office for the scale tests: horizontal corridors (2 m)
/// every 10 m with 4.8 x 3.7 m rooms on both sides behind 1 m doors, vertical corridors every 20 m
/// joining them, at `res` m/cell. Starts: two rows of robots 1 m apart in the first corridor around
/// the middle ("close") or spread over the corridors
/// ("far").
MapSpec office(double side, double res) {
  MapSpec s{"office_" + std::to_string(static_cast<int>(side)), side, side, {}, {}, {}, {}, res};
  std::vector<double> verticals;
  for (double xc = 10.; xc + 1.5 <= side; xc += 20.) verticals.push_back(xc);
  for (double xc : verticals) s.free.push_back({xc - 1., 0.5, xc + 1., side - 0.5});
  // Segments of corridor wall between the vertical corridors, tiled with rooms ~5 m wide.
  std::vector<std::pair<double, double>> segments;
  double left = 0.5;
  for (double xc : verticals) {
    segments.push_back({left, xc - 1.2});
    left = xc + 1.2;
  }
  segments.push_back({left, side - 0.5});
  std::vector<double> corridors;
  for (double yc = 5.; yc + 1. <= side - 0.5; yc += 10.) corridors.push_back(yc);
  for (double yc : corridors) {
    s.free.push_back({0.5, yc - 1., side - 0.5, yc + 1.});
    for (const auto& [a, b] : segments) {
      const int rooms = static_cast<int>((b - a) / 4.);
      if (rooms < 1) continue;
      const double w = (b - a) / rooms;
      for (int r = 0; r < rooms; ++r) {
        const double x = a + r * w, mid = x + w / 2.;
        if (yc + 4.9 <= side - 0.4) {
          s.free.push_back({x + 0.1, yc + 1.2, x + w - 0.1, yc + 4.9});
          s.free.push_back({mid - 0.5, yc + 1.0, mid + 0.5, yc + 1.2});
        }
        if (yc - 4.9 >= 0.4) {
          s.free.push_back({x + 0.1, yc - 4.9, x + w - 0.1, yc - 1.2});
          s.free.push_back({mid - 0.5, yc - 1.2, mid + 0.5, yc - 1.0});
        }
      }
    }
  }
  const double y0 = corridors.front();
  for (int k = 0; k < 20; ++k) {
    const double x = side / 2. + ((k / 2) - 4.5) * 1.0;
    if (x > 1.0 && x < side - 1.0) s.close.push_back({x, y0 + ((k % 2) ? 0.5 : -0.5), 0.});
  }
  // Far: spread over the whole map - ceil(20 / corridors) robots per corridor, evenly along it,
  // staggered by a quarter of the spacing between neighbouring corridors; robot k of the set is in
  // corridor k % corridors, so the first n starts of the set are spread too. A position within 1 m
  // of an earlier one in the same corridor is skipped (small offices hold fewer than 20 far
  // starts; more robots get programmatic starts).
  const std::size_t per = (20 + corridors.size() - 1) / corridors.size();
  for (std::size_t k = 0; k < per * corridors.size() && s.far.size() < 20; ++k) {
    const std::size_t i = k % corridors.size(), j = k / corridors.size();
    const double yc = corridors[i];
    const double x = 1.5 + (side - 3.) * (static_cast<double>(j) + (i % 2 ? 0.75 : 0.25)) / per;
    bool clear = true;
    for (const Start& o : s.far) clear = clear && (o.y != yc || std::abs(o.x - x) >= 1.0);
    if (clear) s.far.push_back({x, yc, 0.});
  }
  return s;
}

/// Write a start file: `comments` as "# " lines, then each set as a list of [x, y, yaw].
void writeStartFile(const std::string& path, const std::vector<std::string>& comments,
                    const std::vector<std::pair<std::string, std::vector<Start>>>& sets) {
  std::ostringstream f;
  for (const auto& c : comments) f << "# " << c << "\n";
  for (const auto& [name, poses] : sets) {
    f << name << ":\n";
    for (const auto& p : poses) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "  - [%.3f, %.3f, %.4f]\n", p.x, p.y, p.yaw);
      f << buf;
    }
  }
  tmrrt::cli::writeFileAtomically(path, f.str());  // a failed write throws, naming the path
}

void writeStarts(const MapSpec& s, const std::string& path) {
  writeStartFile(path,
                 {"Default start poses [x, y, yaw] in the world frame of " + s.name +
                      " (written by make_maps).",
                  "close: next to each other where exploration starts; far: spread over the map."},
                 {{"close", s.close}, {"far", s.far}});
}

/// The bundled maps, written to `out` (make_maps [out_dir]).
int writeBundledMaps(const std::string& out) {
  try {
    for (const auto& spec : {mapA(), mapB(), mapC(), office(10., 0.05), office(20., 0.05),
                             office(40., 0.05), office(100., 0.1)}) {
      const Map2D m = draw(spec);
      tmrrt::map2d::saveMap(m, out + "/" + spec.name);
      writeStarts(spec, out + "/" + spec.name + ".starts.yaml");
      std::cout << spec.name << ": " << m.width() << " x " << m.height() << " cells, free "
                << m.count(Cell::Free) * spec.res * spec.res << " m^2\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "make_maps: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

// --- generated layouts (make_maps --layout ...) ------------------------------------------------

/// \brief What the generator mode was asked for.
struct GeneratorRequest {
  tmrrt::sim::LayoutSpec spec;
  std::string name, out, command;
};

/// \brief The command line: the bundled maps (an optional output folder) or, with --layout, one
/// generated layout.
struct Request {
  bool generate{false};
  GeneratorRequest generator;
  std::string bundled_out = std::string(TMRRT_SOURCE_DIR) + "/maps";
};

/// The request, or the exit code when the tool should stop (help: 0, a bad command line: 2).
std::variant<Request, int> parseRequest(int argc, char** argv) {
  using tmrrt::cli::UsageError;
  Request q;
  GeneratorRequest& r = q.generator;
  std::string kind, doors = "mixed";
  std::vector<std::string> positional;
  double area = r.spec.area, resolution = r.spec.resolution, wall = r.spec.wall_thickness,
         rotation = r.spec.max_rotation_deg;
  std::size_t starts = r.spec.start_count;
  tmrrt::cli::ArgParser args(
      "make_maps",
      "draws the bundled maps map_a, map_b, map_c into OUT_DIR (default: the source's maps/), or "
      "with --layout one generated building into --out DIR (NAME.yaml, NAME.pgm, "
      "NAME.starts.yaml)");
  args.choice("--layout", kind, {"hall", "tree", "loop", "rooms", "mixed"}, "building kind");
  args.whole("--seed", r.spec.seed, 0, std::numeric_limits<std::uint64_t>::max(),
             "seed of the layout (required with --layout)");
  args.text("--out", r.out, "DIR", "output folder of the layout (required with --layout)");
  args.real("--area", area, 100., 20000., "target free floor area [m^2] (default 1000)");
  args.real("--resolution", resolution, 0.02, 0.2, "[m per cell] (default 0.05)");
  args.flag("--scan-style", r.spec.scan_style,
            "laser-scan look: jagged walls, specks, leaks and gaps in outer walls");
  args.real("--max-rotation", rotation, 0., 10.,
            "scan style: rotate the drawing by 0.5 to this many deg (default 3; 0: none)");
  args.choice("--doors", doors, {"narrow", "wide", "mixed"},
              "narrow (0.75-0.9 m), wide (1.2-2.5 m) or mixed");
  args.real("--wall", wall, 0.02, 0.5, "wall thickness [m] (default 0.1)");
  args.count("--starts", starts, 1, 200, "poses in each start set (default 24)");
  args.text("--name", r.name, "NAME",
            "file names NAME.yaml/.pgm/.starts.yaml (default gen_KIND_SEED)");
  args.positionals(positional, "OUT_DIR", "where the bundled maps go");
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  try {
    q.generate = args.given("--layout");
    if (!q.generate) {
      for (const char* flag : {"--seed", "--out", "--area", "--resolution", "--scan-style",
                               "--max-rotation", "--doors", "--wall", "--starts", "--name"})
        if (args.given(flag)) throw UsageError(std::string(flag) + " needs --layout");
      if (positional.size() > 1)
        throw UsageError("one OUT_DIR at most, got " + std::to_string(positional.size()));
      if (!positional.empty()) q.bundled_out = positional.front();
      return q;
    }
    if (!positional.empty())
      throw UsageError("with --layout the output folder is --out, got '" + positional.front() +
                       "'");
    if (!args.given("--seed")) throw UsageError("--seed is missing");
    if (!args.given("--out")) throw UsageError("--out is missing");
    if (args.given("--name") && r.name.find('/') != std::string::npos)
      throw UsageError("--name must be a file name without '/', got '" + r.name + "'");
  } catch (const UsageError& e) {
    std::cerr << "make_maps: " << e.what() << "\n" << args.usage();
    return 2;
  }
  r.spec.kind = *tmrrt::sim::layoutKindFromString(kind);
  r.spec.doors = *tmrrt::sim::doorStyleFromString(doors);
  r.spec.area = area;
  r.spec.resolution = resolution;
  r.spec.wall_thickness = wall;
  r.spec.max_rotation_deg = rotation;
  r.spec.start_count = starts;
  r.command = "make_maps";
  for (int i = 1; i < argc; ++i) r.command += std::string(" ") + argv[i];
  if (r.name.empty())
    r.name = "gen_" + tmrrt::sim::toString(r.spec.kind) + "_" + std::to_string(r.spec.seed);
  return q;
}

std::vector<Start> toStarts(const std::vector<tmrrt::sim::Pose2D>& poses) {
  std::vector<Start> out;
  for (const auto& p : poses) out.push_back({p.x, p.y, p.yaw});
  return out;
}

int runGenerator(const GeneratorRequest& r) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const tmrrt::sim::Layout layout = tmrrt::sim::generateLayout(r.spec);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::create_directories(r.out);
    const std::string base = r.out + "/" + r.name;
    tmrrt::map2d::saveMap(layout.map, base);
    writeStartFile(
        base + ".starts.yaml",
        {"Start poses [x, y, yaw] in the world frame of " + r.name + ", written by:", r.command,
         "close: 2.05 m apart around the entrance; far: spread over the building."},
        {{"close", toStarts(layout.close)}, {"far", toStarts(layout.far)}});
    const double res = r.spec.resolution;
    std::string note;
    if (layout.close.size() < r.spec.start_count || layout.far.size() < r.spec.start_count)
      note += ", room for " + std::to_string(layout.close.size()) + " close and " +
              std::to_string(layout.far.size()) + " far starts only";
    if (layout.draws > 1) note = ", " + std::to_string(layout.draws) + " draws";
    if (layout.sealed) note += ", unreachable regions sealed";
    std::printf("%s: %.2f x %.2f m (%d x %d cells), free %.1f m^2, generated in %.2f s%s\n",
                r.name.c_str(), layout.map.width() * res, layout.map.height() * res,
                layout.map.width(), layout.map.height(), layout.free_area, seconds, note.c_str());
  } catch (const std::exception& e) {
    std::cerr << "make_maps: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto request = parseRequest(argc, argv);
  if (const int* code = std::get_if<int>(&request)) return *code;
  const Request& q = std::get<Request>(request);
  return q.generate ? runGenerator(q.generator) : writeBundledMaps(q.bundled_out);
}
