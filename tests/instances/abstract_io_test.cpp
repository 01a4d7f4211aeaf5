// Tests of the crp-abstract v1 reader (shared spec crp-abstract.md, "crp-abstract,
// version 1"; docs/formats.md): every bad-input case of the spec is rejected with
// one InputError naming the rule and the JSON path; valid files round-trip
// through instance_to_json with unknown fields, per-object extras and meta
// carried through; large instances (256 objects) load.
#include <crp/model.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <string>

using namespace crp;
using nlohmann::json;

namespace {

json base_doc() {
  return json::parse(R"({
    "format": "crp-abstract", "version": 1, "name": "base",
    "exits": ["M", "L", "R"], "start": "M",
    "exit_travel": [[0, 5, 5], [5, 0, 10], [5, 10, 0]],
    "objects": [
      {"name": "a", "options": [{"enter": "M", "leave": "M", "cost": 2.0, "requires": []}]},
      {"name": "b", "options": [
        {"enter": "M", "leave": "M", "cost": 9.0, "requires": []},
        {"enter": "L", "leave": "M", "cost": 1.5, "requires": ["a"]}]},
      {"name": "c", "colour": "red", "options": [{"enter": "R", "leave": "L", "cost": 0, "requires": ["a", "b"]}]}
    ],
    "meta": {"threshold": 12.5, "roles": {"a": "clause"}}
  })");
}

// The InputError message for `text`, or "NO ERROR" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_instance_text(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "NO ERROR";
}
std::string error_of(const json& doc) { return error_of(doc.dump()); }

bool has(const std::string& msg, const std::string& part) { return msg.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("the base document is valid and parses to the expected model") {
  Instance in = parse_instance(base_doc());
  CHECK(in.name == "base");
  REQUIRE(in.exits.size() == 3);
  CHECK(in.start == 0);
  REQUIRE(in.objects.size() == 3);
  CHECK(in.objects[1].options[1].enter == 1);
  CHECK(in.objects[1].options[1].requires_ == std::vector<int>{0});
  CHECK(in.objects[2].options[0].requires_ == std::vector<int>{0, 1});
  CHECK(in.objects[2].options[0].leave == 1);
}

TEST_CASE("broken JSON is rejected with the parser's position") {
  auto m = error_of(std::string("{\"format\": \"crp-abstract\", "));
  CHECK(has(m, "t.json: "));
  CHECK(has(m, "not valid JSON"));
  CHECK(has(m, "line 1"));
  CHECK(has(error_of(std::string("")), "not valid JSON"));
  CHECK(has(error_of(std::string("[1, 2,]")), "not valid JSON"));
}

TEST_CASE("NaN and Infinity cannot be written in JSON: literals, strings and overflow are rejected") {
  json d = base_doc();
  std::string text = d.dump();
  // nlohmann has no NaN/Infinity literals: a syntax error at the value.
  std::string nan_text = text;
  nan_text.replace(nan_text.find("2.0"), 3, "NaN");
  CHECK(has(error_of(nan_text), "not valid JSON"));
  // 1e999 overflows a double: nlohmann throws out_of_range (406), which the
  // reader turns into an InputError with the JSON path of the number.
  std::string big = text;
  big.replace(big.find("2.0"), 3, "1e999");
  auto m = error_of(big);
  CHECK(has(m, "objects[0].options[0].cost"));
  CHECK(has(m, "out of the range of a double"));
  // A 5000-digit overflowing number is quoted by a short prefix only.
  std::string huge = big;
  huge.replace(huge.find("1e999"), 5, std::string(5000, '9') + "e999");
  const std::string mh = error_of(huge);
  CHECK(has(mh, "out of the range of a double"));
  CHECK(mh.size() < 600);
  std::string big_travel = text;
  big_travel.replace(big_travel.find("[[0,5,5]"), 8, "[[0,-1e400,5]");
  CHECK(has(error_of(big_travel), "exit_travel[0][1]"));
  // Strings are not numbers.
  d["objects"][0]["options"][0]["cost"] = "NaN";
  m = error_of(d);
  CHECK(has(m, "objects[0].options[0].cost"));
  CHECK(has(m, "must be a number, got string"));
  d = base_doc();
  d["exit_travel"][1][2] = "Infinity";
  CHECK(has(error_of(d), "exit_travel[1][2]: a travel cost must be a number"));
}

TEST_CASE("format and version are checked") {
  json d = base_doc();
  d.erase("format");
  CHECK(has(error_of(d), "missing required field 'format'"));
  d = base_doc();
  d["format"] = "crp-plan";
  auto m = error_of(d);
  CHECK(has(m, "format: "));
  CHECK(has(m, "crp-abstract"));
  d = base_doc();
  d["version"] = 2;
  CHECK(has(error_of(d), "version: unsupported version 2"));
  d["version"] = "1";
  CHECK(has(error_of(d), "version: unsupported version \"1\""));
  d.erase("version");
  CHECK(has(error_of(d), "missing required field 'version'"));
  CHECK(has(error_of(json::array()), "the instance must be a JSON object"));
}

TEST_CASE("exits: missing, wrong type, empty, duplicate, unknown start") {
  json d = base_doc();
  d.erase("exits");
  CHECK(has(error_of(d), "missing required field 'exits'"));
  d = base_doc();
  d["exits"] = "M";
  CHECK(has(error_of(d), "exits: must be an array"));
  d["exits"] = json::array();
  CHECK(has(error_of(d), "exits: at least one exit"));
  d = base_doc();
  d["exits"][1] = 7;
  CHECK(has(error_of(d), "exits[1]: an exit name must be a string, got number"));
  d["exits"][1] = "";
  CHECK(has(error_of(d), "exits[1]: an exit name must be a non-empty string"));
  d["exits"][1] = "M";
  CHECK(has(error_of(d), "exits[1]: duplicate exit name 'M'"));
  d = base_doc();
  d["start"] = "Q";
  CHECK(has(error_of(d), "start: unknown exit 'Q'"));
  d["start"] = 0;
  CHECK(has(error_of(d), "start: an exit reference must be a string"));
  d.erase("start");
  CHECK(has(error_of(d), "missing required field 'start'"));
  // At most 1024 exits (docs/formats.md, "Input limits"), refused before exit_travel is read.
  d = base_doc();
  d["exits"] = json::array();
  for (int i = 0; i < 1025; ++i) d["exits"].push_back("x" + std::to_string(i));
  CHECK(has(error_of(d), "exits: 1025 exits; at most 1024 are read"));
}

TEST_CASE("exit_travel: required with several exits, square, finite, >= 0, zero diagonal") {
  json d = base_doc();
  d.erase("exit_travel");
  CHECK(has(error_of(d), "missing required field 'exit_travel' (required with more than one exit)"));
  d = base_doc();
  d["exit_travel"][1] = json::array({5, 0});  // ragged
  auto m = error_of(d);
  CHECK(has(m, "exit_travel[1]: matrix is not square"));
  d = base_doc();
  d["exit_travel"].push_back(json::array({0, 0, 0}));  // 4 rows for 3 exits
  CHECK(has(error_of(d), "exit_travel: must have one row per exit"));
  d = base_doc();
  d["exit_travel"][2][2] = 1;
  CHECK(has(error_of(d), "exit_travel[2][2]: the diagonal must be zero"));
  d = base_doc();
  d["exit_travel"][0][1] = -3;
  CHECK(has(error_of(d), "exit_travel[0][1]: a travel cost must be >= 0"));
  d["exit_travel"][0][1] = nullptr;
  CHECK(has(error_of(d), "exit_travel[0][1]: a travel cost must be a number, got null"));
  d["exit_travel"] = 5;
  CHECK(has(error_of(d), "exit_travel: must be a square matrix"));
  d = base_doc();
  d["exit_travel"][0] = 0;
  CHECK(has(error_of(d), "exit_travel[0]: must be an array"));
  // One exit: exit_travel may be omitted.
  json one = json::parse(R"({"format":"crp-abstract","version":1,"exits":["X"],"start":"X",
    "objects":[{"name":"a","options":[{"enter":"X","leave":"X","cost":1}]}]})");
  Instance in = parse_instance(one);
  CHECK(in.exit_travel == std::vector<std::vector<double>>{{0.0}});
}

TEST_CASE("objects: names, options, costs, exits and requirements") {
  json d = base_doc();
  d.erase("objects");
  CHECK(has(error_of(d), "missing required field 'objects'"));
  d = base_doc();
  d["objects"] = json::object();
  CHECK(has(error_of(d), "objects: must be an array"));
  d = base_doc();
  d["objects"][1] = "b";
  CHECK(has(error_of(d), "objects[1]: must be an object, got string"));
  d = base_doc();
  d["objects"][1].erase("name");
  CHECK(has(error_of(d), "objects[1]: missing required field 'name'"));
  d = base_doc();
  d["objects"][2]["name"] = "a";
  CHECK(has(error_of(d), "objects[2].name: duplicate object name 'a'"));
  d["objects"][2]["name"] = "";
  CHECK(has(error_of(d), "objects[2].name: an object name must be a non-empty string"));
  d = base_doc();
  d["objects"][0]["options"] = json::array();
  CHECK(has(error_of(d), "objects[0].options: every object needs at least one removal option"));
  d["objects"][0].erase("options");
  CHECK(has(error_of(d), "objects[0]: missing required field 'options'"));
  d = base_doc();
  d["objects"][1]["options"][1] = 3;
  CHECK(has(error_of(d), "objects[1].options[1]: must be an object"));
  d = base_doc();
  d["objects"][1]["options"][1]["cost"] = -0.5;
  CHECK(has(error_of(d), "objects[1].options[1].cost: an option cost must be >= 0"));
  d["objects"][1]["options"][1].erase("cost");
  CHECK(has(error_of(d), "objects[1].options[1]: missing required field 'cost'"));
  d = base_doc();
  d["objects"][1]["options"][1]["enter"] = "Z";
  CHECK(has(error_of(d), "objects[1].options[1].enter: unknown exit 'Z'"));
  d = base_doc();
  d["objects"][1]["options"][0]["leave"] = true;
  CHECK(has(error_of(d), "objects[1].options[0].leave: an exit reference must be a string, got boolean"));
  d = base_doc();
  d["objects"][1]["options"][1]["requires"][0] = "zz";
  CHECK(has(error_of(d), "objects[1].options[1].requires[0]: unknown object 'zz'"));
  d["objects"][1]["options"][1]["requires"][0] = "b";
  CHECK(has(error_of(d), "objects[1].options[1].requires[0]: an object cannot require itself"));
  d["objects"][1]["options"][1]["requires"][0] = 1;
  CHECK(has(error_of(d), "objects[1].options[1].requires[0]: a required object must be a string"));
  d["objects"][1]["options"][1]["requires"] = "a";
  CHECK(has(error_of(d), "objects[1].options[1].requires: must be an array"));
  d = base_doc();
  d["objects"][2]["options"][0]["requires"][1] = "a";
  CHECK(has(error_of(d), "objects[2].options[0].requires[1]: object 'a' is required twice"));
  d = base_doc();
  d["name"] = 3;
  CHECK(has(error_of(d), "name: must be a string"));
}

TEST_CASE("requirements may name objects that come later in the file") {
  json d = base_doc();
  d["objects"][0]["options"][0]["requires"] = json::array({"c"});
  Instance in = parse_instance(d);
  CHECK(in.objects[0].options[0].requires_ == std::vector<int>{2});
}

TEST_CASE("read_instance names the file and rejects unreadable files") {
  try {
    read_instance(std::string(CRP_TEST_TMP) + "/no-such-file.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(has(e.what(), "no-such-file.json: cannot open file"));
  }
  std::string path = std::string(CRP_TEST_TMP) + "/io_test_bad.json";
  {
    json d = base_doc();
    d["objects"][1]["options"][1]["requires"][0] = "q";
    std::ofstream(path) << d.dump(2);
  }
  try {
    read_instance(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(has(e.what(), path + ": objects[1].options[1].requires[0]: unknown object 'q'"));
  }
}

TEST_CASE("round trip: instance_to_json then parse gives the same model, extras and meta kept") {
  json d = base_doc();
  d["unknown_top_level"] = {1, 2, 3};  // ignored, not an error
  Instance in = parse_instance(d);
  CHECK(in.objects[2].extra == json{{"colour", "red"}});
  CHECK(in.meta == d["meta"]);
  json out = instance_to_json(in);
  CHECK(out["objects"][2]["colour"] == "red");
  CHECK(out["meta"]["threshold"] == 12.5);
  CHECK_FALSE(out.contains("unknown_top_level"));
  Instance back = parse_instance(out);
  CHECK(back.name == in.name);
  CHECK(back.exits == in.exits);
  CHECK(back.start == in.start);
  CHECK(back.exit_travel == in.exit_travel);
  REQUIRE(back.objects.size() == in.objects.size());
  for (std::size_t k = 0; k < in.objects.size(); ++k) {
    CHECK(back.objects[k].name == in.objects[k].name);
    CHECK(back.objects[k].extra == in.objects[k].extra);
    REQUIRE(back.objects[k].options.size() == in.objects[k].options.size());
    for (std::size_t j = 0; j < in.objects[k].options.size(); ++j) {
      const auto& a = in.objects[k].options[j];
      const auto& b = back.objects[k].options[j];
      CHECK(a.enter == b.enter);
      CHECK(a.leave == b.leave);
      CHECK(a.cost == b.cost);
      CHECK(a.requires_ == b.requires_);
    }
  }
  CHECK(back.meta == in.meta);
  CHECK(instance_to_json(back) == out);
}

TEST_CASE("generated instances round-trip, 256 objects load") {
  RandomSpec spec;
  spec.objects = 256;
  spec.exits = 3;
  spec.seed = 42;
  Instance in = random_instance(spec);
  std::string text = instance_to_json(in).dump();
  Instance back = parse_instance_text(text);
  REQUIRE(back.objects.size() == 256);
  CHECK(instance_to_json(back) == instance_to_json(in));
}

TEST_CASE("the shipped abstract instances parse") {
  for (const char* f : {"fig-example.json", "three-exits.json", "cycle-infeasible.json"}) {
    INFO(f);
    Instance in = read_instance(std::string(CRP_SOURCE_DIR) + "/instances/data/" + f);
    CHECK_FALSE(in.objects.empty());
  }
  Instance t = read_instance(std::string(CRP_SOURCE_DIR) + "/instances/data/three-exits.json");
  CHECK(t.objects[4].extra["note"] == "an extra per-object field, carried through");
}
