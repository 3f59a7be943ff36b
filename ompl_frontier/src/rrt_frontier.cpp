#include "tmrrt/ompl_frontier/rrt_frontier.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>
#include <ompl/geometric/PathGeometric.h>

#include "tmrrt/ompl_frontier/motion_classifier.h"
#include "tmrrt/ompl_frontier/nearest_neighbors_grid2d.h"

namespace tmrrt::ompl_frontier {

namespace ob = ompl::base;
using Clock = std::chrono::steady_clock;

struct RRTFrontier::Call {
  std::vector<Eigen::Vector2d> found;  ///< frontier points of this call [m]
  const ob::Goal* goal{nullptr};       ///< goal for solution paths (solve() only)
  bool solved{false};                  ///< a solution path was added in this call
  Clock::time_point start{Clock::now()};
};

namespace {

const ob::SpaceInformationPtr& checkSpace(const ob::SpaceInformationPtr& si) {
  if (!si) throw std::invalid_argument("RRTFrontier: SpaceInformation is null");
  const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si->getStateSpace().get());
  if (space == nullptr || space->getDimension() != 2)
    throw std::invalid_argument("RRTFrontier: the state space must be a RealVectorStateSpace(2)");
  return si;
}

ob::SpaceInformationPtr ownSpace(const std::shared_ptr<const map2d::Map2D>& map) {
  if (!map || map->empty()) throw std::invalid_argument("RRTFrontier: the map is null or empty");
  return makeSpaceInformation(map, mapBox(*map));
}

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// One more on a counter that only this thread writes (other threads only read it).
template <class U>
void bump(std::atomic<U>& counter) {
  counter.store(counter.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
}

}  // namespace

RRTFrontier::RRTFrontier(const ob::SpaceInformationPtr& si, std::shared_ptr<const map2d::Map2D> map)
    : ob::Planner(checkSpace(si), "RRTFrontier"), map_(std::move(map)) {
  if (!map_ || map_->empty()) throw std::invalid_argument("RRTFrontier: the map is null or empty");
  specs_.approximateSolutions = false;
  specs_.directed = true;
  declareParam<double>("range", this, &RRTFrontier::setRange, &RRTFrontier::getRange,
                       "0.:0.1:100.");
  declareParam<bool>("local", this, &RRTFrontier::setLocal, &RRTFrontier::getLocal, "0,1");
  declareParam<unsigned int>("max_frontiers", this, &RRTFrontier::setMaxFrontiers,
                             &RRTFrontier::getMaxFrontiers, "0:1:1000");
  declareParam<std::string>("nearest_neighbors", this, &RRTFrontier::setNearestNeighbors,
                            &RRTFrontier::getNearestNeighbors, "grid,gnat,sqrtapprox,linear");
  addPlannerProgressProperty("frontiers INTEGER",
                             [this] { return std::to_string(frontierCount()); });
  addPlannerProgressProperty("iterations INTEGER",
                             [this] { return std::to_string(iterationCount()); });
  addPlannerProgressProperty("tree size INTEGER", [this] { return std::to_string(treeSize()); });
}

RRTFrontier::RRTFrontier(std::shared_ptr<const map2d::Map2D> map)
    : RRTFrontier(ownSpace(map), map) {}

RRTFrontier::~RRTFrontier() {
  freeMemory();
}

void RRTFrontier::setRange(double range) {
  if (!std::isfinite(range) || range <= 0.)
    throw std::invalid_argument("RRTFrontier: parameter 'range' must be finite and > 0, got " +
                                std::to_string(range));
  range_ = range;
}

void RRTFrontier::setSeed(std::uint_fast32_t seed) {
  rng_.setLocalSeed(seed);
}

std::shared_ptr<ompl::NearestNeighbors<RRTFrontier::Motion*>> RRTFrontier::makeNearestNeighbors(
    const std::string& name) {
  using M = Motion*;
  if (name == "grid")
    return std::make_shared<NearestNeighborsGrid2D<M>>([](const M& m) { return m->pos; });
  if (name == "gnat") return std::make_shared<ompl::NearestNeighborsGNATNoThreadSafety<M>>();
  if (name == "sqrtapprox") return std::make_shared<ompl::NearestNeighborsSqrtApprox<M>>();
  if (name == "linear") return std::make_shared<ompl::NearestNeighborsLinear<M>>();
  return nullptr;
}

void RRTFrontier::setNearestNeighbors(const std::string& name) {
  std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn = makeNearestNeighbors(name);
  if (!nn)
    throw std::invalid_argument(
        "RRTFrontier: parameter 'nearest_neighbors' must be grid, gnat, "
        "sqrtapprox or linear, got '" +
        name + "'");
  nn->setDistanceFunction(
      [this](const Motion* a, const Motion* b) { return distanceFunction(a, b); });
  for (Motion& m : motions_) nn->add(&m);  // in order of growth, so ties resolve as before
  nn_ = std::move(nn);
  nn_name_ = name;
}

void RRTFrontier::setup() {
  ob::Planner::setup();
  if (!nn_) setNearestNeighbors(nn_name_);
}

void RRTFrontier::freeTree() {
  if (nn_) nn_->clear();
  for (const Motion& m : motions_)
    if (m.state != nullptr) si_->freeState(m.state);
  motions_.clear();
  root_ = nullptr;
  tree_size_.store(0, std::memory_order_relaxed);
  ++generation_;  // the records' parents are gone
}

void RRTFrontier::freeMemory() {
  freeTree();
  for (const FrontierRecord& r : records_)
    if (r.state != nullptr) si_->freeState(r.state);
  records_.clear();
  records_head_ = 0;
}

RRTFrontier::Motion* RRTFrontier::addMotion(const Eigen::Vector2d& pos, Motion* parent) {
  Motion& m = motions_.emplace_back();
  m.pos = pos;
  m.parent = parent;
  nn_->add(&m);
  tree_size_.store(motions_.size(), std::memory_order_relaxed);
  return &m;
}

void RRTFrontier::recordFrontier(const Eigen::Vector2d& pos, Motion* parent) {
  FrontierRecord rec;
  rec.pos = pos;
  rec.parent = parent;
  rec.generation = generation_;
  if (records_.size() < kMaxRecordedFrontiers) {
    records_.push_back(rec);
    return;
  }
  FrontierRecord& oldest = records_[records_head_];
  if (oldest.state != nullptr) si_->freeState(oldest.state);
  oldest = rec;
  records_head_ = (records_head_ + 1) % records_.size();
}

ob::State* RRTFrontier::stateOf(const Motion* m) const {
  if (m->state == nullptr) {
    m->state = si_->allocState();
    fromVector(m->pos, m->state);
  }
  return m->state;
}

ob::State* RRTFrontier::stateOf(const FrontierRecord& r) const {
  if (r.state == nullptr) {
    r.state = si_->allocState();
    fromVector(r.pos, r.state);
  }
  return r.state;
}

void RRTFrontier::clear() {
  ob::Planner::clear();
  freeMemory();
  untaken_.clear();
  frontiers_total_ = 0;
  iterations_ = 0;
  first_frontier_time_ = -1.;
  busy_time_ = 0.;
}

void RRTFrontier::setMap(std::shared_ptr<const map2d::Map2D> map) {
  if (!map || map->empty())
    throw std::invalid_argument("RRTFrontier::setMap: the map is null or empty");
  std::lock_guard<std::mutex> lock(map_mutex_);
  pending_map_ = std::move(map);
  map_pending_.store(true, std::memory_order_release);
}

std::shared_ptr<const map2d::Map2D> RRTFrontier::map() const {
  std::lock_guard<std::mutex> lock(map_mutex_);
  return pending_map_ ? pending_map_ : map_;
}

void RRTFrontier::setRobotPose(const Eigen::Vector2d& position) {
  if (!position.allFinite()) throw std::invalid_argument("RRTFrontier::setRobotPose: not finite");
  robot_pose_ = position;
}

void RRTFrontier::refreshMap() {
  bool changed = box_map_ == nullptr;
  if (map_pending_.load(std::memory_order_acquire) &&
      map_pending_.exchange(false, std::memory_order_acq_rel)) {
    std::lock_guard<std::mutex> lock(map_mutex_);
    if (pending_map_) {
      // The same map object handed in again changes nothing unless its revision moved.
      changed = changed || pending_map_.get() != map_.get();
      map_ = std::move(pending_map_);
      pending_map_.reset();
    }
  }
  if (changed || map_->revision() != map_revision_) {
    box_ = knownBox(*map_);
    box_map_ = map_.get();
    map_revision_ = map_->revision();
  }
}

bool RRTFrontier::ensureRoot() {
  if (root_ != nullptr) return true;
  std::optional<Eigen::Vector2d> p = robot_pose_;
  if (!p && pdef_ && pdef_->getStartStateCount() > 0) p = toVector(pdef_->getStartState(0));
  if (!p) return false;
  root_ = addMotion(*p, nullptr);
  return true;
}

bool RRTFrontier::iterate(Call& call) {
  Motion query;
  // The known box grown by `range` on each side, so that edges can leave the known area.
  const Eigen::Vector2d lo = box_->lo - Eigen::Vector2d::Constant(range_);
  const Eigen::Vector2d size = box_->size() + Eigen::Vector2d::Constant(2. * range_);
  query.pos = lo + Eigen::Vector2d(rng_.uniform01(), rng_.uniform01()).cwiseProduct(size);
  Motion* near = nn_->nearest(&query);
  const Eigen::Vector2d d = query.pos - near->pos;
  const double len = d.norm();
  const Eigen::Vector2d x_new =
      len > range_ ? Eigen::Vector2d(near->pos + d * (range_ / len)) : query.pos;
  const MotionClass mc = classifyMotion(*map_, near->pos, x_new);
  bump(iterations_);
  if (mc.type == EdgeClass::Obstacle) return false;
  if (mc.type == EdgeClass::Free) {
    addMotion(x_new, near);
    return false;
  }
  // Frontier.
  call.found.push_back(mc.frontier);
  bump(frontiers_total_);
  if (first_frontier_time_.load(std::memory_order_relaxed) < 0.)
    first_frontier_time_ = busy_time_ + secondsSince(call.start);
  recordFrontier(mc.frontier, near);
  if (call.goal != nullptr && !call.solved && mc.has_last_free) {
    ob::State* end = si_->allocState();
    fromVector(mc.last_free, end);
    if (call.goal->isSatisfied(end)) {
      addSolutionPath(near, mc.last_free);
      call.solved = true;
    }
    si_->freeState(end);
  }
  if (local_) {
    freeTree();
    ensureRoot();
  }
  return true;
}

void RRTFrontier::addSolutionPath(const Motion* last, const Eigen::Vector2d& end) {
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  std::vector<const Motion*> chain;
  for (const Motion* m = last; m != nullptr; m = m->parent) chain.push_back(m);
  ob::State* s = si_->allocState();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    fromVector((*it)->pos, s);
    path->append(s);  // copies the state
  }
  fromVector(end, s);
  path->append(s);
  si_->freeState(s);
  pdef_->addSolutionPath(path, false, 0., getName());
}

template <class Stop>
std::vector<Eigen::Vector2d> RRTFrontier::run(Stop&& stop, Call& call) {
  call.start = Clock::now();
  unsigned int found = 0;
  while (!stop()) {
    refreshMap();
    if (!box_) break;  // nothing known: nothing to sample
    if (iterate(call) && max_frontiers_ > 0 && ++found >= max_frontiers_) break;
  }
  busy_time_ += secondsSince(call.start);
  return std::move(call.found);
}

std::vector<Eigen::Vector2d> RRTFrontier::detect(std::size_t iterations) {
  if (!isSetup()) setup();
  refreshMap();
  if (!ensureRoot())
    throw std::logic_error(
        "RRTFrontier::detect: no root: call setRobotPose() or set a start state");
  Call call;
  std::size_t i = 0;
  return run([&] { return i++ >= iterations; }, call);
}

std::vector<Eigen::Vector2d> RRTFrontier::detect(const ob::PlannerTerminationCondition& ptc) {
  if (!isSetup()) setup();
  refreshMap();
  if (!ensureRoot())
    throw std::logic_error(
        "RRTFrontier::detect: no root: call setRobotPose() or set a start state");
  Call call;
  return run([&] { return ptc(); }, call);
}

ob::PlannerStatus RRTFrontier::solve(const ob::PlannerTerminationCondition& ptc) {
  if (!isSetup()) setup();
  checkValidity();
  refreshMap();
  if (!ensureRoot()) {
    OMPL_ERROR("%s: no start state and no robot pose", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  Call call;
  call.goal = pdef_->getGoal().get();
  std::vector<Eigen::Vector2d> found = run([&] { return ptc(); }, call);
  untaken_.insert(untaken_.end(), found.begin(), found.end());
  return call.solved ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
}

std::vector<Eigen::Vector2d> RRTFrontier::takeFrontiers() {
  std::vector<Eigen::Vector2d> out;
  out.swap(untaken_);
  return out;
}

std::vector<Eigen::Vector2d> RRTFrontier::treeNodes() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(motions_.size());
  for (const Motion& m : motions_) out.push_back(m.pos);
  return out;
}

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> RRTFrontier::treeEdges() const {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  for (const Motion& m : motions_)
    if (m.parent != nullptr) out.emplace_back(m.parent->pos, m.pos);
  return out;
}

std::optional<Eigen::Vector2d> RRTFrontier::root() const {
  if (root_ == nullptr) return std::nullopt;
  return root_->pos;
}

void RRTFrontier::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  for (const Motion& m : motions_) {  // in order of growth
    if (m.parent == nullptr)
      data.addStartVertex(ob::PlannerDataVertex(stateOf(&m)));
    else
      data.addEdge(ob::PlannerDataVertex(stateOf(m.parent)), ob::PlannerDataVertex(stateOf(&m)));
  }
  for (std::size_t i = 0; i < records_.size(); ++i) {  // oldest first
    const FrontierRecord& r = records_[(records_head_ + i) % records_.size()];
    if (r.parent != nullptr && r.generation == generation_)
      data.addEdge(ob::PlannerDataVertex(stateOf(r.parent)),
                   ob::PlannerDataVertex(stateOf(r), kFrontierTag));
    else
      data.addVertex(ob::PlannerDataVertex(stateOf(r), kFrontierTag));
  }
}

}  // namespace tmrrt::ompl_frontier
