// Tests of the generator presets (docs/formats.md#generator; the table in
// instances/model/src/random.cpp): "default" is RandomSpec's defaults, "hard"
// is the 3-exit family with independent enter and leave exits, the preset's
// name is stored in meta.generator.preset, and an unknown name is a
// UsageError listing the valid ones.
#include <crp/model.hpp>

#include <catch2/catch.hpp>

#include <string>

using namespace crp;

TEST_CASE("random_preset: default is RandomSpec's defaults, hard is the documented family") {
  CHECK(random_preset_names() == std::vector<std::string>{"default", "hard"});
  const RandomSpec d = random_preset("default"), def;
  CHECK(d.preset == "default");
  CHECK(d.objects == def.objects);
  CHECK(d.exits == def.exits);
  CHECK(d.same_exit_prob == def.same_exit_prob);
  CHECK(d.req_prob == def.req_prob);
  CHECK(d.cost_lo == def.cost_lo);
  CHECK(d.cost_hi == def.cost_hi);
  const RandomSpec h = random_preset("hard");
  CHECK(h.preset == "hard");
  CHECK(h.exits == 3);
  CHECK(h.min_options == 1);
  CHECK(h.max_options == 3);
  CHECK(h.same_exit_prob == 0.0);
  CHECK(h.req_prob == 0.15);
  CHECK(h.window == 8);
  CHECK(h.max_requires == 3);
  CHECK(h.cost_lo == 1.0);
  CHECK(h.cost_hi == 10.0);
  CHECK(h.travel_lo == 1.0);
  CHECK(h.travel_hi == 6.0);
  CHECK_FALSE(h.allow_cycles);
}

TEST_CASE("random_preset: an unknown name is a usage error naming it and the valid ones") {
  try {
    random_preset("harder");
    FAIL("no error");
  } catch (const UsageError& e) {
    CHECK(std::string(e.what()) == "unknown preset 'harder' (valid: default, hard)");
  }
  CHECK_THROWS_AS(random_preset(""), UsageError);
}

TEST_CASE("random_instance stores the preset, and without one meta.generator is as before") {
  RandomSpec s = random_preset("hard");
  s.objects = 200;
  s.seed = 11;
  const Instance inst = random_instance(s);
  CHECK(inst.meta["generator"]["preset"] == "hard");
  CHECK(inst.meta["generator"]["same_exit_prob"] == 0.0);
  CHECK(inst.exits.size() == 3);
  // Enter and leave are independent: about 2/3 of the options change exit,
  // and every exit is used both ways.
  int options = 0, changed = 0;
  std::vector<int> enters(3, 0), leaves(3, 0);
  for (const auto& o : inst.objects)
    for (const auto& opt : o.options) {
      ++options;
      changed += opt.enter != opt.leave;
      ++enters[opt.enter];
      ++leaves[opt.leave];
    }
  CHECK(changed > options / 2);
  CHECK(changed < options * 5 / 6);
  for (int e = 0; e < 3; ++e) {
    CHECK(enters[e] > 0);
    CHECK(leaves[e] > 0);
  }
  RandomSpec plain;
  CHECK_FALSE(random_instance(plain).meta["generator"].contains("preset"));
  // The preset changes nothing but meta: same draws as the spelled-out spec.
  RandomSpec spelled = s;
  spelled.preset.clear();
  Instance a = random_instance(spelled), b = inst;
  a.meta = b.meta = nlohmann::json::object();
  CHECK(instance_to_json(a) == instance_to_json(b));
}
