#pragma once
// Internal: LazyPRM* whose roadmap outlives map updates. Only the vertices and edges near a change
// lose their validity verdict and get their cost recomputed; the rest of the roadmap is kept.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>

#include <functional>

namespace strata::planning::detail {

class ReusableLazyPrmStar : public ompl::geometric::LazyPRMstar {
 public:
  using ompl::geometric::LazyPRMstar::LazyPRMstar;

  /// Adds sampled milestones until `ptc` (the roadmap a later query starts from). Needs setup().
  void grow(const ompl::base::PlannerTerminationCondition& ptc);

  /// Marks as unchecked every vertex for which `vertex_affected` holds and every edge for which
  /// `edge_affected` holds, and recomputes those edges' costs with the current objective.
  /// @return the number of edges touched.
  std::size_t invalidate(const std::function<bool(const ompl::base::State*)>& vertex_affected,
                         const std::function<bool(const ompl::base::State*, const ompl::base::State*)>&
                             edge_affected);

  /// Ends the query like clearQuery; the query's start and goal vertices stay in the roadmap with
  /// their validity unknown (they may lack room to turn, which later queries then find out).
  void forget_query();

  std::size_t vertex_count() const { return milestoneCount(); }
};

}  // namespace strata::planning::detail
