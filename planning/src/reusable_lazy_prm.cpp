#include "reusable_lazy_prm.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/planners/prm/ConnectionStrategy.h>

#include <boost/graph/adjacency_list.hpp>

namespace strata::planning::detail {

ReusableLazyPrmStar::ReusableLazyPrmStar(const ompl::base::SpaceInformationPtr& si,
                                         unsigned neighbours)
    : ompl::geometric::LazyPRM(si, neighbours == 0), neighbours_(neighbours) {
  setName(neighbours == 0 ? "LazyPRMstar" : "LazyPRM");
}

ReusableLazyPrmStar::~ReusableLazyPrmStar() { freeMemory(); }

void ReusableLazyPrmStar::setup() {
  ompl::geometric::LazyPRM::setup();
  ConnectionStrategy nearest = connectionStrategy_;
  if (neighbours_ > 0) nearest = ompl::geometric::KStrategy<Vertex>(neighbours_, nn_);
  connectionStrategy_ = [this, nearest](const Vertex m) -> const std::vector<Vertex>& {
    connect_ = nearest(m);
    if (is_goal_ && !startM_.empty() && is_goal_(stateProperty_[m]))
      connect_.push_back(startM_.front());
    return connect_;
  };
}

void ReusableLazyPrmStar::grow(const ompl::base::PlannerTerminationCondition& ptc) {
  if (!sampler_) sampler_ = si_->allocStateSampler();
  ompl::base::State* work = si_->allocState();
  while (!ptc) {
    sampler_->sampleUniform(work);
    addMilestone(si_->cloneState(work));  // lazily: checked when a query's path uses it
  }
  si_->freeState(work);
}

void ReusableLazyPrmStar::forget_query() {
  // The ends were valid under the query's exemption (no room to turn needed there): make later
  // queries check them again as ordinary vertices, which removes those without room to turn.
  for (const Vertex v : startM_) vertexValidityProperty_[v] = VALIDITY_UNKNOWN;
  for (const Vertex v : goalM_) vertexValidityProperty_[v] = VALIDITY_UNKNOWN;
  clearQuery();
}

std::size_t ReusableLazyPrmStar::invalidate(
    const std::function<bool(const ompl::base::State*)>& vertex_affected,
    const std::function<bool(const ompl::base::State*, const ompl::base::State*)>& edge_affected,
    const std::function<bool(const ompl::base::State*, const ompl::base::State*)>& cost_affected) {
  for (const Vertex v : boost::make_iterator_range(boost::vertices(g_))) {
    if (vertex_affected(stateProperty_[v])) vertexValidityProperty_[v] = VALIDITY_UNKNOWN;
  }
  std::size_t recosted = 0;
  for (const Edge e : boost::make_iterator_range(boost::edges(g_))) {
    const ompl::base::State* a = stateProperty_[boost::source(e, g_)];
    const ompl::base::State* b = stateProperty_[boost::target(e, g_)];
    if (!edge_affected(a, b)) continue;
    edgeValidityProperty_[e] = VALIDITY_UNKNOWN;
    if (opt_ && cost_affected(a, b)) {
      weightProperty_[e] = opt_->motionCost(a, b);
      ++recosted;
    }
  }
  return recosted;
}

}  // namespace strata::planning::detail
