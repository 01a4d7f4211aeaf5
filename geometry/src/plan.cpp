// crp-plan v1 for scenes (shared spec crp-abstract.md, crp-plan section):
// the abstract plan fields plus, per step, the grasp, base pose and the two
// shortest paths that realise it (paper Section 3.2), so a plan can be drawn
// and replayed without re-planning.
#include <crp/geometry.hpp>

#include <algorithm>
#include <exception>
#include <thread>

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
  // Each step is realised in the state before it; detail() is safe from
  // several threads at once, so the steps are shared among the cores.
  const std::size_t m = r.steps.size();
  std::vector<ObjectSet> before(m, ObjectSet(p.num_objects()));
  for (std::size_t i = 1; i < m; ++i) {
    before[i] = before[i - 1];
    before[i].add(r.steps[i - 1].object);
  }
  std::vector<StepDetail> details(m);
  const std::size_t workers = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 8);
  std::vector<std::exception_ptr> failed(workers);
  auto work = [&](std::size_t w) {
    try {
      for (std::size_t i = w; i < m; i += workers)
        details[i] = p.detail(before[i], r.steps[i].object, r.steps[i].option);
    } catch (...) {
      failed[w] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
  for (std::size_t i = 0; i < m; ++i) {
    const StepDetail& d = details[i];
    json& js = plan["steps"][i];
    if (d.ok) {
      js["grasp"] = {{"contacts", poly({d.grasp.contact[0], d.grasp.contact[1]})},
                     {"fingers", {poly(d.grasp.finger[0]), poly(d.grasp.finger[1])}}};
      js["base"] = pt(d.base.at);
      js["path_in"] = poly(d.path_in);
      js["path_out"] = poly(d.path_out);
    }
  }
  return plan;
}

}  // namespace crp::geo
