// crp-plan v1 for scenes (shared spec crp-abstract.md, crp-plan section):
// the abstract plan fields plus, per step, the grasp, base pose and the two
// shortest paths that realise it (paper Section 3.2), so a plan can be drawn
// and replayed without re-planning.
#include <crp/geometry.hpp>

namespace crp::geo {

using nlohmann::json;

namespace {
json pt(Point p) { return json::array({p.x, p.y}); }
json poly(const std::vector<Point>& v) {
  json a = json::array();
  for (auto p : v) a.push_back(pt(p));
  return a;
}
}  // namespace

json scene_plan_to_json(const SceneProblem& p, const SolverChoice& choice, const RunOptions& opt, const Result& r) {
  json plan = plan_to_json(p, p.scene().name, choice, opt, r);
  plan["instance_format"] = "crp-scene";
  if (!plan.contains("steps")) return plan;
  const Timing& tm = p.scene().timing;
  if (tm.given)
    plan["execution_time_s"] = r.cost / tm.speed + static_cast<double>(r.steps.size()) * (tm.grasp_s + tm.release_s);
  ObjectSet removed(p.num_objects());
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const Step& s = r.steps[i];
    StepDetail d = p.detail(removed, s.object, s.option);
    json& js = plan["steps"][i];
    if (d.ok) {
      js["grasp"] = {{"contacts", poly({d.grasp.contact[0], d.grasp.contact[1]})},
                     {"fingers", {poly(d.grasp.finger[0]), poly(d.grasp.finger[1])}}};
      js["base"] = pt(d.base.at);
      js["path_in"] = poly(d.path_in);
      js["path_out"] = poly(d.path_out);
    }
    removed.add(s.object);
  }
  return plan;
}

}  // namespace crp::geo
