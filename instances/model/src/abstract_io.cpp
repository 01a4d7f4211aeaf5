// Reader and writer of crp-abstract v1 and writer of crp-plan v1 (data layer) (shared spec
// crp-abstract.md; docs/formats.md). Every rule violation is reported once,
// as an InputError naming the rule and the JSON path where it was broken.
#include <crp/input.hpp>
#include <crp/json_path.hpp>
#include <crp/model.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

namespace crp {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    json_path::fail(source_, path, what);
  }

  const json& field(const json& obj, const std::string& path, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing required field '") + key + "'");
    return *it;
  }

  std::string name(const json& v, const std::string& path, const char* what) const {
    if (!v.is_string()) fail(path, std::string(what) + " must be a string, got " + v.type_name());
    auto s = v.get<std::string>();
    if (s.empty()) fail(path, std::string(what) + " must be a non-empty string");
    return s;
  }

  double number(const json& v, const std::string& path, const char* what) const {
    if (!v.is_number()) fail(path, std::string(what) + " must be a number, got " + v.type_name());
    double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, std::string(what) + " must be finite");
    if (x < 0) fail(path, std::string(what) + " must be >= 0, got " + input::quote_value(v));
    return x;
  }

 private:
  std::string_view source_;
};

using json_path::at;
using json_path::dot;

}  // namespace

Instance parse_instance(const json& doc, std::string_view source) {
  Reader rd(source);
  if (!doc.is_object()) rd.fail("", std::string("the instance must be a JSON object, got ") + doc.type_name());

  const json& fmt = rd.field(doc, "", "format");
  if (!fmt.is_string() || fmt.get<std::string>() != "crp-abstract")
    rd.fail("format", "expected \"crp-abstract\", got " + input::quote_value(fmt));
  const json& ver = rd.field(doc, "", "version");
  if (!ver.is_number_integer() || ver.get<long long>() != 1)
    rd.fail("version", "unsupported version " + input::quote_value(ver) + " (this reader knows version 1)");

  Instance inst;
  if (auto it = doc.find("name"); it != doc.end()) {
    if (!it->is_string()) rd.fail("name", std::string("must be a string, got ") + it->type_name());
    inst.name = it->get<std::string>();
  }
  if (auto it = doc.find("meta"); it != doc.end()) inst.meta = *it;

  // exits
  const json& exits = rd.field(doc, "", "exits");
  if (!exits.is_array()) rd.fail("exits", std::string("must be an array of names, got ") + exits.type_name());
  if (exits.empty()) rd.fail("exits", "at least one exit is required");
  // The travel closure costs |E|^3: a bound on |E| keeps the work near the
  // file's size (docs/formats.md, "Input limits").
  constexpr std::size_t kMaxExits = 1024;
  if (exits.size() > kMaxExits)
    rd.fail("exits", std::to_string(exits.size()) + " exits; at most " + std::to_string(kMaxExits) + " are read");
  std::unordered_map<std::string, int> exit_id;
  for (std::size_t i = 0; i < exits.size(); ++i) {
    auto nm = rd.name(exits[i], at("exits", i), "an exit name");
    if (!exit_id.emplace(nm, static_cast<int>(i)).second)
      rd.fail(at("exits", i), "duplicate exit name '" + nm + "'");
    inst.exits.push_back(nm);
  }
  const int ne = static_cast<int>(inst.exits.size());
  auto exit_ref = [&](const json& v, const std::string& path) {
    auto nm = rd.name(v, path, "an exit reference");
    auto it = exit_id.find(nm);
    if (it == exit_id.end()) rd.fail(path, "unknown exit '" + nm + "'");
    return it->second;
  };
  inst.start = exit_ref(rd.field(doc, "", "start"), "start");

  // exit_travel
  auto tr = doc.find("exit_travel");
  if (tr == doc.end()) {
    if (ne > 1) rd.fail("", "missing required field 'exit_travel' (required with more than one exit)");
    inst.exit_travel = {{0.0}};
  } else {
    if (!tr->is_array()) rd.fail("exit_travel", std::string("must be a square matrix (array of arrays), got ") + tr->type_name());
    if (static_cast<int>(tr->size()) != ne)
      rd.fail("exit_travel", "must have one row per exit: " + std::to_string(ne) + " rows expected, got " +
                                 std::to_string(tr->size()));
    inst.exit_travel.assign(ne, std::vector<double>(ne, 0.0));
    for (int i = 0; i < ne; ++i) {
      const json& row = (*tr)[i];
      std::string rp = at("exit_travel", i);
      if (!row.is_array()) rd.fail(rp, std::string("must be an array (a matrix row), got ") + row.type_name());
      if (static_cast<int>(row.size()) != ne)
        rd.fail(rp, "matrix is not square: row has " + std::to_string(row.size()) + " entries, expected " +
                        std::to_string(ne));
      for (int j = 0; j < ne; ++j) {
        double x = rd.number(row[j], at(rp, j), "a travel cost");
        if (i == j && x != 0.0) rd.fail(at(rp, j), "the diagonal must be zero, got " + input::quote_value(row[j]));
        inst.exit_travel[i][j] = x;
      }
    }
  }

  // objects: names first, so that requirements may point forward.
  const json& objs = rd.field(doc, "", "objects");
  if (!objs.is_array()) rd.fail("objects", std::string("must be an array, got ") + objs.type_name());
  std::unordered_map<std::string, int> obj_id;
  for (std::size_t k = 0; k < objs.size(); ++k) {
    std::string op = at("objects", k);
    if (!objs[k].is_object()) rd.fail(op, std::string("must be an object, got ") + objs[k].type_name());
    auto nm = rd.name(rd.field(objs[k], op, "name"), dot(op, "name"), "an object name");
    if (!obj_id.emplace(nm, static_cast<int>(k)).second)
      rd.fail(dot(op, "name"), "duplicate object name '" + nm + "'");
  }
  inst.objects.resize(objs.size());
  for (std::size_t k = 0; k < objs.size(); ++k) {
    std::string op = at("objects", k);
    Object& ob = inst.objects[k];
    ob.name = objs[k]["name"].get<std::string>();
    for (auto it = objs[k].begin(); it != objs[k].end(); ++it)
      if (it.key() != "name" && it.key() != "options") ob.extra[it.key()] = it.value();
    const json& opts = rd.field(objs[k], op, "options");
    std::string opp = dot(op, "options");
    if (!opts.is_array()) rd.fail(opp, std::string("must be an array, got ") + opts.type_name());
    if (opts.empty()) rd.fail(opp, "every object needs at least one removal option");
    for (std::size_t i = 0; i < opts.size(); ++i) {
      std::string p = at(opp, i);
      const json& o = opts[i];
      if (!o.is_object()) rd.fail(p, std::string("must be an object, got ") + o.type_name());
      Option opt;
      opt.enter = exit_ref(rd.field(o, p, "enter"), dot(p, "enter"));
      opt.leave = exit_ref(rd.field(o, p, "leave"), dot(p, "leave"));
      opt.cost = rd.number(rd.field(o, p, "cost"), dot(p, "cost"), "an option cost");
      if (auto rq = o.find("requires"); rq != o.end()) {
        std::string rp = dot(p, "requires");
        if (!rq->is_array()) rd.fail(rp, std::string("must be an array of object names, got ") + rq->type_name());
        std::set<int> seen;
        for (std::size_t r = 0; r < rq->size(); ++r) {
          auto rn = rd.name((*rq)[r], at(rp, r), "a required object");
          auto f = obj_id.find(rn);
          if (f == obj_id.end()) rd.fail(at(rp, r), "unknown object '" + rn + "'");
          if (f->second == static_cast<int>(k)) rd.fail(at(rp, r), "an object cannot require itself ('" + rn + "')");
          if (!seen.insert(f->second).second) rd.fail(at(rp, r), "object '" + rn + "' is required twice");
          opt.requires_.push_back(f->second);
        }
      }
      ob.options.push_back(std::move(opt));
    }
  }
  return inst;
}

namespace {

// A SAX pass run only after json::parse failed: it tracks the JSON path of
// the value being read, so that lexer-level errors (a syntax error, or a
// number such as 1e999 that overflows a double, which nlohmann reports as
// out_of_range rather than parse_error) are reported with a path too.
class PathTracker : public nlohmann::json_sax<json> {
 public:
  std::string path_at_error;
  std::string token;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    frames_.push_back({false, -1, ""});
    return true;
  }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    frames_.push_back({true, -1, ""});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception&) override {
    // The failing value has not been counted yet: it is the next array slot.
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.array) {
        p += '[';
        p += std::to_string(f.index + (i + 1 == frames_.size() ? 1 : 0));
        p += ']';
      } else if (!f.key.empty()) {
        if (!p.empty()) p += '.';
        p += f.key;
      }
    }
    path_at_error = p;
    token = last_token;
    return false;
  }

 private:
  struct Frame {
    bool array;
    long index;
    std::string key;
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  std::vector<Frame> frames_;
};

}  // namespace

Instance parse_instance_text(std::string_view text, std::string_view source) {
  json doc;
  try {
    doc = input::parse_json(text, source);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for e.g. 1e999
    PathTracker tracker;
    json::sax_parse(text.begin(), text.end(), &tracker, nlohmann::detail::input_format_t::json, true);
    std::string msg;
    if (!source.empty()) msg += std::string(source) + ": ";
    msg += (tracker.path_at_error.empty() ? std::string("(document)") : tracker.path_at_error) + ": ";
    if (e.id == 406)
      msg += "not valid JSON: the number '" + input::quote(tracker.token) +
             "' is out of the range of a double (numbers must be finite): " + input::short_what(e.what());
    else
      msg += std::string("not valid JSON: ") + input::short_what(e.what());
    throw InputError(msg);
  }
  return parse_instance(doc, source);
}

Instance read_instance(const std::string& path) { return parse_instance_text(input::read_file(path), path); }

int exit_index(const Instance& inst, std::string_view name) {
  for (std::size_t i = 0; i < inst.exits.size(); ++i)
    if (inst.exits[i] == name) return static_cast<int>(i);
  return -1;
}

int object_index(const Instance& inst, std::string_view name) {
  for (std::size_t i = 0; i < inst.objects.size(); ++i)
    if (inst.objects[i].name == name) return static_cast<int>(i);
  return -1;
}

json instance_to_json(const Instance& inst) {
  json doc = json::object();
  doc["format"] = "crp-abstract";
  doc["version"] = 1;
  if (!inst.name.empty()) doc["name"] = inst.name;
  doc["exits"] = inst.exits;
  doc["start"] = inst.exits.at(inst.start);
  doc["exit_travel"] = inst.exit_travel;
  json objs = json::array();
  for (const auto& ob : inst.objects) {
    json o = ob.extra.is_object() ? ob.extra : json::object();
    o["name"] = ob.name;
    json opts = json::array();
    for (const auto& op : ob.options) {
      json req = json::array();
      for (int r : op.requires_) req.push_back(inst.objects.at(r).name);
      opts.push_back({{"enter", inst.exits.at(op.enter)},
                      {"leave", inst.exits.at(op.leave)},
                      {"cost", op.cost},
                      {"requires", req}});
    }
    o["options"] = opts;
    objs.push_back(o);
  }
  doc["objects"] = objs;
  doc["meta"] = inst.meta;
  return doc;
}

json plan_record_to_json(const PlanRecord& r) {
  json plan = json::object();
  plan["format"] = "crp-plan";
  plan["version"] = 1;
  plan["instance"] = r.instance;
  plan["solver"] = r.solver;
  plan["params"] = r.params;
  plan["seed"] = r.seed;
  plan["status"] = r.status;
  const bool has_plan = r.status == "optimal" || r.status == "feasible";
  if (has_plan) plan["cost"] = r.cost;
  if (std::isfinite(r.lower_bound)) plan["lower_bound"] = r.lower_bound;
  plan["time_s"] = r.time_s;
  plan["expanded"] = r.expanded;
  plan["stored"] = r.stored;
  plan["peak_bytes"] = r.peak_bytes;
  if (!r.stop_reason.empty()) plan["stop_reason"] = r.stop_reason;
  if (r.deferred >= 0) plan["deferred"] = r.deferred;
  if (has_plan) {
    json steps = json::array();
    for (const auto& s : r.steps)
      steps.push_back({{"object", s.object}, {"option", s.option}, {"enter", s.enter}, {"leave", s.leave},
                       {"cost", s.cost}});
    plan["steps"] = steps;
  }
  return plan;
}

}  // namespace crp
