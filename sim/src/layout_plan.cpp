#include "layout_plan.h"

#include <algorithm>
#include <cmath>

namespace tmrrt::sim::layout {

namespace {

constexpr double kEps = 1e-6;          // [m] tolerance of box comparisons
constexpr double kFurnitureGap = 0.8;  // [m] free space between furniture and walls
constexpr double kMinRoom = 2.5;       // [m] shortest room side

/// The interval [lo, hi] two boxes share along `axis`; lo > hi when they do not overlap.
std::pair<double, double> sharedStretch(const Box& a, const Box& b, Axis axis) {
  if (axis == Axis::X) return {std::max(a.x0, b.x0), std::min(a.x1, b.x1)};
  return {std::max(a.y0, b.y0), std::min(a.y1, b.y1)};
}

/// The axis along which the wall between two floors runs (Y when they lie side by side in x);
/// nullopt when they overlap.
std::optional<Axis> wallAxis(const Box& a, const Box& b) {
  if (a.x1 <= b.x0 + kEps || b.x1 <= a.x0 + kEps) return Axis::Y;
  if (a.y1 <= b.y0 + kEps || b.y1 <= a.y0 + kEps) return Axis::X;
  return std::nullopt;
}

/// Does `inner` lie inside `outer`?
bool contains(const Box& outer, const Box& inner) {
  return inner.x0 >= outer.x0 - kEps && inner.x1 <= outer.x1 + kEps &&
         inner.y0 >= outer.y0 - kEps && inner.y1 <= outer.y1 + kEps;
}

/// Centreline of a corridor box along `axis`.
LayoutSegment centreline(const Box& b, Axis axis) {
  LayoutSegment s;
  if (axis == Axis::X) {
    s.a = {b.x0, (b.y0 + b.y1) / 2.};
    s.b = {b.x1, (b.y0 + b.y1) / 2.};
    s.width = b.height();
  } else {
    s.a = {(b.x0 + b.x1) / 2., b.y0};
    s.b = {(b.x0 + b.x1) / 2., b.y1};
    s.width = b.width();
  }
  return s;
}

/// A branch centreline from its base (at the parent corridor) to its dead end.
LayoutSegment branchLine(const Box& b, Axis axis, int dir) {
  LayoutSegment s = centreline(b, axis);
  if (dir < 0) std::swap(s.a, s.b);
  return s;
}

}  // namespace

std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

bool Box::separated(const Box& o, double gap) const {
  return x1 + gap <= o.x0 + kEps || o.x1 + gap <= x0 + kEps || y1 + gap <= o.y0 + kEps ||
         o.y1 + gap <= y0 + kEps;
}

Box alongAxis(Axis axis, double a0, double a1, double n0, double n1) {
  if (a0 > a1) std::swap(a0, a1);
  if (n0 > n1) std::swap(n0, n1);
  return axis == Axis::X ? Box{a0, n0, a1, n1} : Box{n0, a0, n1, a1};
}

// --- Plan ------------------------------------------------------------------------------------

double Plan::freeArea() const {
  double a = 0.;
  for (const Box& b : floors) a += b.area();
  for (const Box& b : doors) a += b.area();
  for (const Box& b : blocks) a -= b.area();
  return a;
}

Box Plan::bounds() const {
  Box out{1e300, 1e300, -1e300, -1e300};
  for (const auto* list : {&floors, &doors})
    for (const Box& b : *list) {
      out.x0 = std::min(out.x0, b.x0);
      out.y0 = std::min(out.y0, b.y0);
      out.x1 = std::max(out.x1, b.x1);
      out.y1 = std::max(out.y1, b.y1);
    }
  return out;
}

void Plan::translate(double dx, double dy) {
  for (auto* list : {&floors, &doors, &blocks})
    for (Box& b : *list) b = {b.x0 + dx, b.y0 + dy, b.x1 + dx, b.y1 + dy};
  const Eigen::Vector2d d(dx, dy);
  for (auto* list : {&corridors, &branches})
    for (LayoutSegment& s : *list) {
      s.a += d;
      s.b += d;
    }
  entrance += d;
}

void Plan::turnHalf() {
  for (auto* list : {&floors, &doors, &blocks})
    for (Box& b : *list) b = {-b.x1, -b.y1, -b.x0, -b.y0};
  for (auto* list : {&corridors, &branches})
    for (LayoutSegment& s : *list) {
      s.a = -s.a;
      s.b = -s.b;
    }
  entrance = -entrance;
}

void Plan::append(const Plan& o) {
  floors.insert(floors.end(), o.floors.begin(), o.floors.end());
  doors.insert(doors.end(), o.doors.begin(), o.doors.end());
  blocks.insert(blocks.end(), o.blocks.begin(), o.blocks.end());
  corridors.insert(corridors.end(), o.corridors.begin(), o.corridors.end());
  branches.insert(branches.end(), o.branches.begin(), o.branches.end());
  rooms += o.rooms;
  shelves += o.shelves;
  pillars += o.pillars;
  loops += o.loops;
}

// --- PlanBuilder -------------------------------------------------------------------------------

PlanBuilder::PlanBuilder(double resolution, double wall, const DoorWidths& doors, Rng& rng)
    : res_(resolution), wall_(wall), doors_(doors), rng_(rng) {}

double PlanBuilder::snap(double v) const {
  return std::round(v / res_) * res_;
}

Box PlanBuilder::snapped(const Box& b) const {
  return {snap(b.x0), snap(b.y0), snap(b.x1), snap(b.y1)};
}

bool PlanBuilder::fits(const Box& b, double gap, int ignore) const {
  if (b.y0 < floor_limit_ - kEps) return false;
  for (std::size_t i = 0; i < plan_.floors.size(); ++i)
    if (static_cast<int>(i) != ignore && !b.separated(plan_.floors[i], gap)) return false;
  return true;
}

int PlanBuilder::addFloor(const Box& b) {
  plan_.floors.push_back(snapped(b));
  return static_cast<int>(plan_.floors.size()) - 1;
}

int PlanBuilder::addCorridor(const Box& b, Axis axis) {
  const int i = addFloor(b);
  plan_.corridors.push_back(centreline(plan_.floors[i], axis));
  return i;
}

void PlanBuilder::addBlock(const Box& b) {
  plan_.blocks.push_back(snapped(b));
}

double PlanBuilder::doorWidth(double room) {
  const bool wide =
      doors_.style == DoorStyle::Wide || (doors_.style == DoorStyle::Mixed && rng_.chance(0.5));
  double w = wide ? rng_.uniform(doors_.wide_min, doors_.wide_max)
                  : rng_.uniform(doors_.narrow_min, doors_.narrow_max);
  w = std::min(w, room);
  double cells = std::ceil(w / res_ - kEps);
  if (cells * res_ > room + kEps) cells = std::floor(room / res_ + kEps);
  return cells * res_ >= doors_.narrow_min - kEps ? cells * res_ : 0.;
}

bool PlanBuilder::addDoorBetween(int a, int b, double jamb) {
  const auto axis = wallAxis(plan_.floors[a], plan_.floors[b]);
  if (!axis) return false;
  const auto [lo, hi] = sharedStretch(plan_.floors[a], plan_.floors[b], *axis);
  if (hi - lo < doors_.narrow_min + 2. * jamb - kEps) return false;
  const double w = doorWidth(hi - lo - 2. * jamb);
  if (w <= 0.) return false;
  return addDoorAt(a, b, rng_.uniform(lo + jamb + w / 2., hi - jamb - w / 2.), w);
}

bool PlanBuilder::addDoorAt(int a, int b, double along, double width) {
  const Box& A = plan_.floors[a];
  const Box& B = plan_.floors[b];
  const auto axis = wallAxis(A, B);
  if (!axis || width <= 0.) return false;
  const auto [lo, hi] = sharedStretch(A, B, *axis);
  if (hi - lo < width - kEps) return false;
  // Across the wall: from the near side of one floor to the near side of the other.
  const double c0 = *axis == Axis::Y ? std::min(A.x1, B.x1) : std::min(A.y1, B.y1);
  const double c1 = *axis == Axis::Y ? std::max(A.x0, B.x0) : std::max(A.y0, B.y0);
  if (c1 - c0 > 3. * wall_ + kEps) return false;  // not one wall apart
  const double d0 = std::clamp(snap(along - width / 2.), snap(lo), snap(hi - width));
  plan_.doors.push_back(alongAxis(*axis, d0, d0 + width, c0, c1));
  return true;
}

std::optional<Box> PlanBuilder::longestFitting(Axis axis, double start, int dir, double n0,
                                               double n1, double min_len, double max_len,
                                               double gap, int ignore) const {
  auto box = [&](double len) { return snapped(alongAxis(axis, start, start + dir * len, n0, n1)); };
  if (max_len < min_len || !fits(box(min_len), gap, ignore)) return std::nullopt;
  if (fits(box(max_len), gap, ignore)) return box(max_len);
  double ok = min_len, bad = max_len;  // a longer box contains a shorter one: bisect
  while (bad - ok > 0.25) {
    const double mid = (ok + bad) / 2.;
    (fits(box(mid), gap, ignore) ? ok : bad) = mid;
  }
  return box(ok);
}

void PlanBuilder::markRoom(int index, double furniture) {
  ++plan_.rooms;
  furnish_.emplace_back(index, furniture);
}

void PlanBuilder::furnishRooms() {
  for (const auto& [index, chance] : furnish_) {
    if (!rng_.chance(chance)) continue;
    const Box room = plan_.floors[index];
    if (rng_.chance(0.5)) {
      if (!placeDesk(room)) placeTable(room);
    } else {
      placeTable(room);
    }
  }
  furnish_.clear();
}

bool PlanBuilder::clearOfDoors(const Box& b, double gap) const {
  for (const Box& d : plan_.doors)
    if (!b.separated(d, gap)) return false;
  return true;
}

bool PlanBuilder::placeTable(const Box& room) {
  const double g = kFurnitureGap;
  const double max_w = std::min(1.6, room.width() - 2. * g - 0.4);
  const double max_h = std::min(1.2, room.height() - 2. * g - 0.4);
  if (max_w < 0.6 || max_h < 0.6) return false;
  const double w = rng_.uniform(0.6, max_w), h = rng_.uniform(0.6, max_h);
  const double x = rng_.uniform(room.x0 + g, room.x1 - g - w);
  const double y = rng_.uniform(room.y0 + g, room.y1 - g - h);
  const Box table = snapped({x, y, x + w, y + h});
  if (!contains(room, table) || !clearOfDoors(table, g)) return false;
  plan_.blocks.push_back(table);
  return true;
}

bool PlanBuilder::placeDesk(const Box& room) {
  const double g = kFurnitureGap;
  const int side = rng_.integer(0, 3);  // 0 south, 1 north, 2 west, 3 east wall
  const Axis axis = side < 2 ? Axis::X : Axis::Y;
  const double a0 = axis == Axis::X ? room.x0 : room.y0;
  const double a1 = axis == Axis::X ? room.x1 : room.y1;
  const double len = std::min(rng_.uniform(1.0, 1.8), a1 - a0 - 2. * g);
  if (len < 0.8) return false;
  const double depth = rng_.uniform(0.5, 0.8);
  const double start = rng_.uniform(a0 + g, a1 - g - len);
  const double wall = side == 0 ? room.y0 : side == 1 ? room.y1 : side == 2 ? room.x0 : room.x1;
  const double inward = (side == 0 || side == 2) ? depth : -depth;
  const Box desk = snapped(alongAxis(axis, start, start + len, wall, wall + inward));
  if (!contains(room, desk) || !clearOfDoors(desk, 1.0)) return false;
  plan_.blocks.push_back(desk);
  return true;
}

// --- rows of rooms -----------------------------------------------------------------------------

namespace {

/// The width of the next room of a row starting at `a` [m]: the last room of the row takes what
/// is left when a further room would not fit.
double nextRoomWidth(Rng& rng, const RoomRow& row, double a, double wall) {
  double w = rng.uniform(row.min_width, row.max_width);
  const double rest = row.to - (a + w + wall);
  if (rest < row.min_width && row.to - a <= row.max_width * 1.4) w = row.to - a;
  return std::min(w, row.to - a);
}

}  // namespace

std::vector<int> addRoomRow(PlanBuilder& b, const RoomRow& row) {
  const double t = b.wall();
  const Box c = b.plan().floors[row.corridor];
  const double edge =
      row.axis == Axis::X ? (row.side > 0 ? c.y1 : c.y0) : (row.side > 0 ? c.x1 : c.x0);
  const double c0 = row.axis == Axis::X ? c.x0 : c.y0, c1 = row.axis == Axis::X ? c.x1 : c.y1;
  const double jamb = 0.2, door_min = b.doorWidths().narrow_min + 2. * jamb;  // [m]
  std::vector<int> rooms;
  int prev = -1;
  for (double a = row.from; a + row.min_width <= row.to + kEps;) {
    const double w = nextRoomWidth(b.rng(), row, a, t);
    // The room must share enough wall with its corridor for a door.
    const double shared = std::min(a + w, c1) - std::max(a, c0);
    int index = -1;
    if (w >= kMinRoom - kEps && shared >= door_min) {
      for (double depth : {row.depth, row.depth * 0.75, std::max(kMinRoom, row.depth * 0.55)}) {
        const double n0 = edge + row.side * t;
        const Box room = b.snapped(alongAxis(row.axis, a, a + w, n0, n0 + row.side * depth));
        if (depth < kMinRoom - kEps || !b.fits(room, t)) continue;
        index = b.addFloor(room);
        break;
      }
    }
    if (index >= 0 && b.addDoorBetween(row.corridor, index, jamb)) {
      b.markRoom(index, row.furniture);
      if (prev >= 0 && b.rng().chance(row.neighbour_doors)) b.addDoorBetween(prev, index, jamb);
      rooms.push_back(index);
      prev = index;
    } else {
      if (index >= 0) b.plan().floors.pop_back();
      prev = -1;
    }
    a += w + t;
  }
  return rooms;
}

// --- hall --------------------------------------------------------------------------------------

namespace {

/// Where the shelf rows of a hall break for cross aisles: segments [y0, y1] between `from` and
/// `to` [m].
std::vector<std::pair<double, double>> shelfSegments(Rng& rng, double from, double to) {
  std::vector<std::pair<double, double>> segs;
  const double cross = rng.uniform(1.6, 3.2);  // [m] width of the cross aisles
  for (double y0 = from; to - y0 >= 2.;) {
    double y1 = std::min(y0 + rng.uniform(6., 14.), to);
    if (to - y1 < cross + 2.) y1 = to;
    segs.emplace_back(y0, y1);
    y0 = y1 + cross;
  }
  return segs;
}

/// One shelf row at [x, x + depth] along the segments, now and then missing or split.
void addShelfRow(PlanBuilder& b, double x, double depth,
                 const std::vector<std::pair<double, double>>& segs) {
  Rng& r = b.rng();
  for (const auto& [y0, y1] : segs) {
    if (r.chance(0.08)) continue;  // a missing rack
    std::vector<std::pair<double, double>> pieces{{y0, y1}};
    if (y1 - y0 >= 5. && r.chance(0.15)) {  // a gap between two racks
      const double g = r.uniform(1.2, 2.0), at = r.uniform(y0 + 1.5, y1 - 1.5 - g);
      pieces = {{y0, at}, {at + g, y1}};
    }
    for (const auto& [p0, p1] : pieces) {
      if (p1 - p0 < 1.0) continue;
      b.addBlock({x, p0, x + depth, p1});
      ++b.plan().shelves;
    }
  }
}

/// Pillars every 8-12 m along the lines `ys` (the staging zone, the cross aisles) wherever they
/// stay 1 m from shelves, walls and the entrance area.
void addPillars(PlanBuilder& b, const Box& hall, const Eigen::Vector2d& entrance,
                const std::vector<double>& ys) {
  Rng& r = b.rng();
  const double px = r.uniform(8., 12.), size = r.uniform(0.4, 0.6);
  const double x0 = hall.x0 + r.uniform(0.3, 0.7) * px;
  const std::size_t shelves = b.plan().blocks.size();
  for (double y : ys)
    for (double x = x0; x < hall.x1; x += px) {
      const Box p = b.snapped({x - size / 2., y - size / 2., x + size / 2., y + size / 2.});
      bool ok = p.x0 >= hall.x0 + 1. && p.x1 <= hall.x1 - 1. && p.y0 >= hall.y0 + 1. &&
                p.y1 <= hall.y1 - 1. && (p.centre() - entrance).norm() >= 3.;
      for (std::size_t i = 0; i < shelves && ok; ++i) ok = p.separated(b.plan().blocks[i], 1.);
      if (!ok) continue;
      b.plan().blocks.push_back(p);
      ++b.plan().pillars;
    }
}

}  // namespace

void buildHall(PlanBuilder& b, double area, double stretch, bool lobby) {
  Rng& r = b.rng();
  const bool offices = area >= 500. && r.chance(0.7);
  const double hall_area = area * (offices ? 0.85 : 1.) / 0.74 * stretch * stretch;
  const double aspect = r.uniform(1.2, 1.8);
  const double w = b.snap(std::sqrt(hall_area * aspect)), h = b.snap(hall_area / w);
  const int hall = b.addFloor({0., 0., w, h});
  const Box hb = b.plan().floors[hall];
  // Open staging zone at the entrance side, aisles along the walls, then the shelf rows.
  const double staging = std::clamp(0.15 * h, 3.5, 9.);
  const double margin_l = r.uniform(offices ? 2.0 : 1.5, 3.0), margin_r = r.uniform(1.5, 3.0);
  const double margin_top = r.uniform(1.5, 2.5);
  const double depth = r.uniform(0.9, 1.3), aisle = r.uniform(1.2, 3.0);  // [m]
  const auto segs = shelfSegments(r, staging, h - margin_top);
  for (double x = margin_l; x + depth + margin_r <= w;) {
    addShelfRow(b, x, depth, segs);
    x += depth + std::clamp(aisle + r.uniform(-0.3, 0.3), 1.2, 3.0);
  }
  b.plan().entrance = {w / 2., lobby ? staging / 2. : 1.};
  b.plan().entrance_floor = hall;
  std::vector<double> lines{staging / 2.};  // pillar lines: staging zone, cross aisles
  for (std::size_t i = 0; i + 1 < segs.size(); ++i)
    lines.push_back((segs[i].second + segs[i + 1].first) / 2.);
  addPillars(b, hb, b.plan().entrance, lines);
  if (offices) {
    RoomRow row;
    row.corridor = hall;
    row.axis = Axis::Y;
    row.side = r.chance(0.5) ? -1 : 1;
    row.from = 0.;
    row.to = h;
    row.depth = r.uniform(4., 6.);
    row.min_width = 3.5;
    row.max_width = 6.;
    row.neighbour_doors = 0.3;
    row.furniture = 0.6;
    addRoomRow(b, row);
  }
  b.furnishRooms();
}

// --- tree --------------------------------------------------------------------------------------

namespace {

/// A room at the dead end of corridor `c` (running along `axis`, ending in direction `dir`), with
/// a door; false when it does not fit.
bool addEndRoom(PlanBuilder& b, int c, Axis axis, int dir) {
  Rng& r = b.rng();
  const Box cb = b.plan().floors[c];
  const double t = b.wall();
  const double deep = r.uniform(3.5, 6.5), wide = r.uniform(3.5, 6.5);
  const double end = axis == Axis::X ? (dir > 0 ? cb.x1 : cb.x0) : (dir > 0 ? cb.y1 : cb.y0);
  const double mid = axis == Axis::X ? cb.centre().y() : cb.centre().x();
  const double shift = r.uniform(-0.3, 0.3) * wide;
  const Box room = b.snapped(alongAxis(axis, end + dir * t, end + dir * (t + deep),
                                       mid + shift - wide / 2., mid + shift + wide / 2.));
  if (!b.fits(room, t)) return false;
  const int i = b.addFloor(room);
  if (!b.addDoorBetween(c, i, 0.1)) {
    b.plan().floors.pop_back();
    return false;
  }
  b.markRoom(i, 0.5);
  return true;
}

/// \brief A corridor of a tree with what is needed to line it with rooms.
struct TreeCorridor {
  int index;
  Axis axis;
  int dir;      ///< direction it grows from its base
  double base;  ///< coordinate of its base along the axis [m]
};

/// A corridor branching off `parent` at `at` [m] along the parent's axis, to side `side`; the
/// longest that keeps `gap` from other floors, between 4 m and `max_len`.
std::optional<TreeCorridor> branchOff(PlanBuilder& b, const TreeCorridor& parent, double at,
                                      int side, double width, double max_len, double gap) {
  const Box pb = b.plan().floors[parent.index];
  const Axis axis = parent.axis == Axis::X ? Axis::Y : Axis::X;
  const double start = axis == Axis::X ? (side > 0 ? pb.x1 : pb.x0) : (side > 0 ? pb.y1 : pb.y0);
  const auto box =
      b.longestFitting(axis, start, side, at, at + width, 4., max_len, gap, parent.index);
  if (!box) return std::nullopt;
  const int i = b.addCorridor(*box, axis);
  return TreeCorridor{i, axis, side, start};
}

/// Rooms along both sides of a tree corridor (each side with chance 0.85).
void lineWithRooms(PlanBuilder& b, const TreeCorridor& c, double depth) {
  const Box cb = b.plan().floors[c.index];
  const double t = b.wall();
  for (int side : {-1, 1}) {
    if (!b.rng().chance(0.85)) continue;
    RoomRow row;
    row.corridor = c.index;
    row.axis = c.axis;
    row.side = side;
    row.from = (c.axis == Axis::X ? cb.x0 : cb.y0) + t;
    row.to = (c.axis == Axis::X ? cb.x1 : cb.y1) - t;
    row.depth = depth * b.rng().uniform(0.85, 1.15);
    row.min_width = 3.;
    row.max_width = 5.5;
    row.neighbour_doors = 0.;  // a tree: every room is a dead end
    addRoomRow(b, row);
  }
}

}  // namespace

void buildTree(PlanBuilder& b, double area, double stretch, bool lobby) {
  Rng& r = b.rng();
  const double s = std::sqrt(area) * stretch;  // [m] length scale
  const double t = b.wall();
  const double wm = r.uniform(1.8, 2.6), wb = r.uniform(1.3, 2.0), depth = r.uniform(3.2, 5.);
  const double gap = 2. * t + 3.;  // [m] between unrelated corridors: room for a row of rooms
  double y0 = 0.;
  if (lobby) {
    const double lx = r.uniform(6., 9.), ly = r.uniform(5., 7.);
    b.addFloor({-lx / 2., 0., lx / 2., ly});
    y0 = b.plan().floors.back().y1;
    b.plan().entrance = b.plan().floors.back().centre();
  }
  const double length = s * r.uniform(0.75, 1.0);
  const int spine = b.addCorridor({-wm / 2., y0, wm / 2., y0 + length}, Axis::Y);
  if (!lobby) {
    b.plan().entrance = {0., 1.};
    b.setFloorLimit(y0);
  }
  b.plan().entrance_floor = lobby ? 0 : spine;
  const TreeCorridor trunk{spine, Axis::Y, 1, y0};
  std::vector<TreeCorridor> branches, subs;
  for (double y = y0 + gap + r.uniform(0., 2.); y + wb < y0 + length - 2.;) {
    const int side = r.sign();
    const double max_len = s * r.uniform(0.35, 0.8);
    auto br = branchOff(b, trunk, y, side, wb, max_len, gap);
    if (!br) br = branchOff(b, trunk, y, -side, wb, max_len, gap);
    if (br) branches.push_back(*br);
    y += wb + r.uniform(3.5, 9.);
  }
  for (const TreeCorridor& br : branches) {
    const Box bb = b.plan().floors[br.index];
    const double len = br.axis == Axis::X ? bb.width() : bb.height();
    if (len < 9. || !r.chance(0.65)) continue;
    const int count = r.integer(1, 2);
    for (int k = 0; k < count; ++k) {
      const double at = br.base + br.dir * r.uniform(4., len - 2.);
      const double w = r.uniform(1.2, wb);
      const double lo = br.dir > 0 ? at : at - w;
      if (auto sub = branchOff(b, br, lo, r.sign(), w, s * r.uniform(0.2, 0.5), gap))
        subs.push_back(*sub);
    }
  }
  for (const auto* list : {&branches, &subs})
    for (const TreeCorridor& c : *list) {
      const Box cb = b.plan().floors[c.index];
      b.plan().branches.push_back(branchLine(cb, c.axis, c.dir));
      if (r.chance(0.55)) addEndRoom(b, c.index, c.axis, c.dir);
    }
  if (r.chance(0.5)) addEndRoom(b, spine, Axis::Y, 1);
  lineWithRooms(b, trunk, depth);
  for (const auto* list : {&branches, &subs})
    for (const TreeCorridor& c : *list) lineWithRooms(b, c, depth);
  b.furnishRooms();
}

// --- loop --------------------------------------------------------------------------------------

namespace {

/// \brief The corridor grid of a loop building: outer ring and cross corridors.
struct RingGrid {
  std::vector<double> xs;       ///< x of the vertical corridors' centres, ring sides included [m]
  std::vector<double> ys;       ///< y of the horizontal corridors' centres [m]
  std::vector<int> horizontal;  ///< floor index of the horizontal corridor j
  std::vector<std::vector<int>> vertical;  ///< [i][j]: vertical corridor i between j and j + 1
};

/// Centres of `count` cross corridors spread over (0, length), jittered, plus both ends.
std::vector<double> corridorCentres(Rng& r, double length, int count, double w) {
  std::vector<double> c{w / 2.};
  for (int i = 1; i <= count; ++i)
    c.push_back(length * i / (count + 1) + r.uniform(-0.08, 0.08) * length / (count + 1));
  c.push_back(length - w / 2.);
  return c;
}

/// Lay the ring and cross corridors (horizontal ones run the full width, vertical ones between).
RingGrid layRingGrid(PlanBuilder& b, double rx, double ry, int ncx, int ncy, double w) {
  RingGrid g;
  g.xs = corridorCentres(b.rng(), rx, ncx, w);
  g.ys = corridorCentres(b.rng(), ry, ncy, w);
  for (double& x : g.xs) x = b.snap(x);
  for (double& y : g.ys) y = b.snap(y);
  const double hw = b.snap(w / 2.);
  for (double y : g.ys)
    g.horizontal.push_back(
        b.addCorridor({g.xs.front() - hw, y - hw, g.xs.back() + hw, y + hw}, Axis::X));
  g.vertical.resize(g.xs.size());
  for (std::size_t i = 0; i < g.xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < g.ys.size(); ++j)
      g.vertical[i].push_back(
          b.addCorridor({g.xs[i] - hw, g.ys[j] + hw, g.xs[i] + hw, g.ys[j + 1] - hw}, Axis::Y));
  return g;
}

/// A row of rooms along corridor `c` on `side`, over [from, to] [m].
void ringRow(PlanBuilder& b, int c, Axis axis, int side, double from, double to, double depth) {
  RoomRow row;
  row.corridor = c;
  row.axis = axis;
  row.side = side;
  row.from = from;
  row.to = to;
  row.depth = depth;
  row.min_width = 3.;
  row.max_width = 6.;
  row.neighbour_doors = 0.15;
  addRoomRow(b, row);
}

/// Rooms inside cell (i, j) of the grid facing its four corridors; the middle stays a courtyard.
void lineCell(PlanBuilder& b, const RingGrid& g, std::size_t i, std::size_t j, double depth) {
  const double t = b.wall();
  const Box bottom = b.plan().floors[g.horizontal[j]], top = b.plan().floors[g.horizontal[j + 1]];
  const Box left = b.plan().floors[g.vertical[i][j]], right = b.plan().floors[g.vertical[i + 1][j]];
  const double x0 = left.x1 + t, x1 = right.x0 - t, y0 = bottom.y1 + t, y1 = top.y0 - t;
  const double d = std::min(depth, (std::min(x1 - x0, y1 - y0) - t) / 2.);
  if (d < kMinRoom) return;
  ringRow(b, g.horizontal[j], Axis::X, 1, x0, x1, d);
  ringRow(b, g.horizontal[j + 1], Axis::X, -1, x0, x1, d);
  ringRow(b, g.vertical[i][j], Axis::Y, 1, y0, y1, d);
  ringRow(b, g.vertical[i + 1][j], Axis::Y, -1, y0, y1, d);
}

}  // namespace

void buildLoop(PlanBuilder& b, double area, double stretch, bool lobby) {
  Rng& r = b.rng();
  const double t = b.wall();
  const double w = r.uniform(1.5, 2.4), d_out = r.uniform(3.2, 5.5), d_in = r.uniform(3., 4.5);
  const double aspect = r.uniform(1.2, 1.8);
  const double rx = std::sqrt(area * aspect) * 0.62 * stretch, ry = rx / aspect;
  const int ncx = static_cast<int>(std::sqrt(area * aspect) * 0.62 / r.uniform(20., 28.));
  const int ncy = static_cast<int>(std::sqrt(area / aspect) * 0.62 / r.uniform(20., 28.));
  const RingGrid g = layRingGrid(b, b.snap(rx), b.snap(ry), ncx, ncy, w);
  b.plan().loops = (ncx + 1) * (ncy + 1);
  const Box south = b.plan().floors[g.horizontal.front()];
  const double mid = b.snap(south.centre().x());
  if (lobby) {
    const double lx = r.uniform(6., 9.), ly = r.uniform(4.5, 6.5);
    const int l = b.addFloor({mid - lx / 2., south.y0 - t - ly, mid + lx / 2., south.y0 - t});
    b.addDoorAt(l, g.horizontal.front(), mid, b.snap(r.uniform(2., 3.)));
    b.plan().entrance = b.plan().floors[l].centre();
    b.plan().entrance_floor = l;
  } else {
    const double hw = b.snap(w / 2.);
    b.plan().entrance_floor =
        b.addCorridor({mid - hw, south.y0 - t - d_out, mid + hw, south.y0}, Axis::Y);
    b.plan().entrance = {mid, south.y0 - t - d_out + 1.};
  }
  for (std::size_t i = 0; i + 1 < g.xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < g.ys.size(); ++j)
      if (r.chance(0.75)) lineCell(b, g, i, j, d_in);
  const Box north = b.plan().floors[g.horizontal.back()];
  ringRow(b, g.horizontal.front(), Axis::X, -1, south.x0, south.x1, d_out);
  ringRow(b, g.horizontal.back(), Axis::X, 1, north.x0, north.x1, d_out);
  for (std::size_t j = 0; j < g.vertical.front().size(); ++j) {
    const Box wv = b.plan().floors[g.vertical.front()[j]];
    ringRow(b, g.vertical.front()[j], Axis::Y, -1, wv.y0, wv.y1, d_out);
    ringRow(b, g.vertical.back()[j], Axis::Y, 1, wv.y0, wv.y1, d_out);
  }
  b.furnishRooms();
}

// --- rooms -------------------------------------------------------------------------------------

namespace {

/// \brief One corridor of an office floor and the depth of its two rows of rooms.
struct OfficeCorridor {
  int index;
  double depth_below, depth_above;  ///< [m]
  std::vector<int> below, above;    ///< room floors
};

/// Doors between back-to-back rooms of two rows (overlapping by 1.6 m or more), with chance p.
void backToBackDoors(PlanBuilder& b, const std::vector<int>& lower, const std::vector<int>& upper,
                     double p) {
  for (int a : lower)
    for (int c : upper) {
      const Box& A = b.plan().floors[a];
      const Box& C = b.plan().floors[c];
      const double overlap = std::min(A.x1, C.x1) - std::max(A.x0, C.x0);
      if (overlap >= 1.6 && C.y0 - A.y1 <= b.wall() + kEps && b.rng().chance(p))
        b.addDoorBetween(a, c, 0.2);
    }
}

/// Stretches [x0, x1] of a corridor side between the cross connectors at `cuts` (centres, width
/// `w`), `wall` [m] from each.
std::vector<std::pair<double, double>> stretchesBetween(double x0, double x1,
                                                        const std::vector<double>& cuts, double w,
                                                        double wall) {
  std::vector<std::pair<double, double>> out;
  double a = x0;
  for (double c : cuts) {
    out.emplace_back(a, c - w / 2. - wall);
    a = c + w / 2. + wall;
  }
  out.emplace_back(a, x1);
  return out;
}

}  // namespace

void buildRooms(PlanBuilder& b, double area, double stretch, bool lobby) {
  Rng& r = b.rng();
  const double t = b.wall();
  const double w = r.uniform(1.4, 2.0), wc = r.uniform(1.6, 2.2);  // corridor, connector [m]
  const double band = w + 2. * 3.25 + 3. * t;  // [m] of floor depth per corridor
  // As many corridors as give the floor an aspect ratio of 1 to 2.5.
  const double aspect = r.uniform(1., 2.5);
  const int k = std::max(1, static_cast<int>(std::lround(std::sqrt(area / aspect) / band)));
  const double length = b.snap(std::max(8., stretch * area / (k * band) * 1.08));
  // Corridors stacked from y = 0: a row of rooms, the corridor, a row, a wall, the next row...
  std::vector<OfficeCorridor> cors;
  double y = 0.;
  for (int i = 0; i < k; ++i) {
    OfficeCorridor c{0, r.uniform(2.5, 4.), r.uniform(2.5, 4.), {}, {}};
    y += (i == 0 ? 0. : t) + c.depth_below + t;
    c.index = b.addCorridor({0., y, length, y + w}, Axis::X);
    y = b.plan().floors[c.index].y1 + t + c.depth_above;
    cors.push_back(c);
  }
  const double bottom = lobby ? -t : 0.;  // a piece's entrance is its lowest floor
  const double top = b.plan().floors[cors.back().index].y1;
  const int conn = b.addCorridor({-wc, bottom, 0., top}, Axis::Y);
  // Cross connectors through the rows of long floors (each closes loops between corridors).
  std::vector<double> cuts;
  const int ncuts = static_cast<int>(length / r.uniform(30., 45.));
  for (int i = 1; i <= ncuts && k > 1; ++i) cuts.push_back(b.snap(length * i / (ncuts + 1)));
  for (std::size_t i = 0; i + 1 < cors.size(); ++i)
    for (double c : cuts)
      b.addCorridor({c - w / 2., b.plan().floors[cors[i].index].y1, c + w / 2.,
                     b.plan().floors[cors[i + 1].index].y0},
                    Axis::Y);
  if (lobby) {
    const double lx = r.uniform(5., 8.), ly = r.uniform(4., 6.);
    const int l = b.addFloor({-wc / 2. - lx / 2., -t - ly, -wc / 2. + lx / 2., -t});
    b.plan().floors[conn].y0 = b.plan().floors[l].y1;
    b.plan().entrance = b.plan().floors[l].centre();
    b.plan().entrance_floor = l;
  } else {
    b.plan().entrance = {-wc / 2., bottom + 1.};
    b.plan().entrance_floor = conn;
  }
  for (OfficeCorridor& c : cors)
    for (int side : {-1, 1})
      for (const auto& [from, to] : stretchesBetween(t, length, cuts, w, t)) {
        RoomRow row;
        row.corridor = c.index;
        row.axis = Axis::X;
        row.side = side;
        row.from = from;
        row.to = to;
        row.depth = side < 0 ? c.depth_below : c.depth_above;
        row.min_width = 2.5;
        row.max_width = 4.;
        row.neighbour_doors = 0.3;
        row.furniture = 0.5;
        auto rooms = addRoomRow(b, row);
        auto& list = side < 0 ? c.below : c.above;
        list.insert(list.end(), rooms.begin(), rooms.end());
      }
  for (std::size_t i = 0; i + 1 < cors.size(); ++i)
    backToBackDoors(b, cors[i].above, cors[i + 1].below, 0.12);
  if (r.chance(0.6)) {
    const Box cb = b.plan().floors[conn];
    RoomRow row;
    row.corridor = conn;
    row.axis = Axis::Y;
    row.side = -1;
    row.from = lobby ? cb.y0 + t : cb.y0;
    row.to = cb.y1;
    row.depth = r.uniform(2.5, 4.);
    row.min_width = 2.5;
    row.max_width = 4.;
    row.neighbour_doors = 0.3;
    row.furniture = 0.5;
    addRoomRow(b, row);
  }
  b.furnishRooms();
}

// --- mixed -------------------------------------------------------------------------------------

namespace {

/// Build one piece of a mixed layout (no lobby: its entrance is at the bottom of its plan).
Plan buildPiece(LayoutKind kind, PlanBuilder& parent, double area, double stretch) {
  PlanBuilder b(parent.resolution(), parent.wall(), parent.doorWidths(), parent.rng());
  switch (kind) {
    case LayoutKind::Hall:
      buildHall(b, area, stretch, false);
      break;
    case LayoutKind::Tree:
      buildTree(b, area, stretch, false);
      break;
    case LayoutKind::Loop:
      buildLoop(b, area, stretch, false);
      break;
    default:
      buildRooms(b, area, stretch, false);
      break;
  }
  return b.plan();
}

}  // namespace

void buildMixed(PlanBuilder& b, double area, double stretch) {
  Rng& r = b.rng();
  const double t = b.wall();
  const double w = b.snap(r.uniform(2.0, 3.0));
  const double lx = r.uniform(6., 9.), ly = std::max(w + 2., r.uniform(5., 7.));
  const int lobby = b.addFloor({-lx, -ly / 2., 0., ly / 2.});
  const int spine = b.addCorridor({0., -w / 2., 1., w / 2.}, Axis::X);
  b.plan().entrance = b.plan().floors[lobby].centre();
  b.plan().entrance_floor = lobby;
  const int n = std::clamp(1 + static_cast<int>(std::lround(area / 1500.)), 2, 5);
  std::vector<LayoutKind> kinds{LayoutKind::Hall, LayoutKind::Tree, LayoutKind::Loop,
                                LayoutKind::Rooms};
  for (int i = 3; i > 0; --i) std::swap(kinds[i], kinds[r.integer(0, i)]);
  std::vector<double> share(n);
  double sum = 0.;
  for (double& f : share) sum += (f = r.uniform(0.7, 1.3));
  double cursor[2] = {t + r.uniform(0., 2.), t + r.uniform(0., 2.)};  // above, below [m]
  int side = r.integer(0, 1);
  std::vector<std::pair<int, double>> links;  // piece entrance floor, entrance x
  for (int i = 0; i < n; ++i, side ^= 1) {
    Plan p = buildPiece(kinds[i % 4], b, area * 0.9 * share[i] / sum, stretch);
    if (side == 1) p.turnHalf();
    Box bb = p.bounds();
    const double dx = b.snap(cursor[side] - bb.x0);
    const Box sb = b.plan().floors[spine];
    const double dy = side == 0 ? sb.y1 + t - bb.y0 : sb.y0 - t - bb.y1;
    p.translate(dx, b.snap(dy));
    cursor[side] = p.bounds().x1 + t + b.snap(r.uniform(0.5, 3.));
    links.emplace_back(static_cast<int>(b.plan().floors.size()) + p.entrance_floor, p.entrance.x());
    b.plan().append(p);
  }
  b.plan().floors[spine].x1 = b.snap(std::max(cursor[0], cursor[1]) + r.uniform(1., 3.));
  b.plan().corridors.front().b.x() = b.plan().floors[spine].x1;
  for (const auto& [floor, x] : links) {
    const Box& f = b.plan().floors[floor];
    const double room = std::min(f.x1, b.plan().floors[spine].x1) - f.x0 - 0.4;
    b.addDoorAt(spine, floor, x, b.doorWidth(std::min(room, 2.5)));
  }
}

Plan buildPlan(LayoutKind kind, double resolution, double wall, const DoorWidths& doors, Rng& rng,
               double area, double stretch) {
  PlanBuilder b(resolution, wall, doors, rng);
  switch (kind) {
    case LayoutKind::Hall:
      buildHall(b, area, stretch, true);
      break;
    case LayoutKind::Tree:
      buildTree(b, area, stretch, true);
      break;
    case LayoutKind::Loop:
      buildLoop(b, area, stretch, true);
      break;
    case LayoutKind::Rooms:
      buildRooms(b, area, stretch, true);
      break;
    case LayoutKind::Mixed:
      buildMixed(b, area, stretch);
      break;
  }
  return b.plan();
}

}  // namespace tmrrt::sim::layout
