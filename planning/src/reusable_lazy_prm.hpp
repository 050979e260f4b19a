#pragma once
// Internal: LazyPRM* whose roadmap outlives map updates. Only the vertices and edges near a change
// lose their validity verdict and get their cost recomputed; the rest of the roadmap is kept.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>

#include <functional>

namespace strata::planning::detail {

class ReusableLazyPrmStar : public ompl::geometric::LazyPRM {
 public:
  /// `neighbours` > 0: each new vertex connects to that many nearest ones (LazyPRM); 0: to
  /// e (1 + 1 / d) log n of them (LazyPRM*).
  ReusableLazyPrmStar(const ompl::base::SpaceInformationPtr& si, unsigned neighbours);
  /// Frees the roadmap's states: OMPL 1.5's ~LazyPRM() is defaulted and leaks every vertex state
  /// (LeakSanitizer found it). freeMemory() empties the graph, so a base that frees too is safe.
  ~ReusableLazyPrmStar() override;
  void setup() override;

  /// While set, the query's goal is connected to the query's start too (besides its nearest
  /// vertices), so that a straight motion between them is always among the candidates: through
  /// a door barely wider than the robot, random vertices never line up.
  void set_goal_test(std::function<bool(const ompl::base::State*)> is_goal) {
    is_goal_ = std::move(is_goal);
  }

  /// Adds sampled milestones until `ptc` (the roadmap a later query starts from). Needs setup().
  void grow(const ompl::base::PlannerTerminationCondition& ptc);

  /// Marks as unchecked every vertex for which `vertex_affected` holds and every edge for which
  /// `edge_affected` holds, and recomputes with the current objective the costs of the edges for
  /// which `cost_affected` holds. @return the number of edges whose cost was recomputed.
  std::size_t invalidate(
      const std::function<bool(const ompl::base::State*)>& vertex_affected,
      const std::function<bool(const ompl::base::State*, const ompl::base::State*)>& edge_affected,
      const std::function<bool(const ompl::base::State*, const ompl::base::State*)>& cost_affected);

  /// Ends the query like clearQuery; the query's start and goal vertices stay in the roadmap with
  /// their validity unknown (they may lack room to turn, which later queries then find out).
  void forget_query();

  std::size_t vertex_count() const { return milestoneCount(); }
  const ompl::base::State* state_of(Vertex v) const { return stateProperty_[v]; }

 private:
  unsigned neighbours_;
  std::function<bool(const ompl::base::State*)> is_goal_;
  std::vector<Vertex> connect_;  // what the connection strategy returns
};

}  // namespace strata::planning::detail
