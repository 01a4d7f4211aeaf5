// Reader, writer and validator of MPSAT files: DIMACS CNF plus the
// `c mpsat-order` line (shared spec mpsat.md; paper Section 4.1). Every
// syntax error and every broken MPSAT rule (1: clause size and variables,
// 2: monotone, 3: p count, 4: no crossing on a side) throws one InputError
// that names the rule and the line or clauses involved.
#include "internal.hpp"

#include <crp/input.hpp>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace crp::mpsat {
namespace {

constexpr long long kMaxVars = 100000;  // docs/mpsat.md: work stays proportional to the file

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// Whole-token integer parse; false on garbage or overflow.
bool to_int(std::string_view t, long long& out) {
  if (t.empty()) return false;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (*b == '+') ++b;  // from_chars does not accept a leading '+'
  if (b == e) return false;
  auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e && out > -1000000000LL && out < 1000000000LL;
}

// "file:LINE: " (or "line LINE: " without a file name).
std::string loc(const std::string& src, int line) {
  return (src.empty() ? "line " : src + ":") + std::to_string(line) + ": ";
}

std::string clause_name(std::size_t i, const std::vector<int>& lines) {
  std::string s = "clause " + std::to_string(i + 1);
  if (i < lines.size()) s += " (line " + std::to_string(lines[i]) + ")";
  return s;
}

std::string literals(const std::vector<int>& c) {
  std::string s;
  for (int l : c) s += std::to_string(l) + " ";
  return s + "0";
}

}  // namespace

namespace detail {

void check_clause(const Formula& f, std::size_t i, const std::vector<int>& lines, const std::string& where) {
  const auto& c = f.clauses[i];
  const std::string name = clause_name(i, lines);
  if (c.empty() || c.size() > 3)
    throw InputError(where + "rule 1 (1 to 3 literals per clause): " + name + " has " + std::to_string(c.size()) +
                     " literals: " + literals(c));
  for (std::size_t a = 0; a < c.size(); ++a) {
    const int v = std::abs(c[a]);
    if (c[a] == 0 || v > f.num_vars)
      throw InputError(where + "rule 1 (variables in 1..N): " + name + " uses variable " + std::to_string(v) +
                       " but the formula has N = " + std::to_string(f.num_vars) + ": " + literals(c));
    for (std::size_t b = 0; b < a; ++b)
      if (std::abs(c[b]) == v)
        throw InputError(where + "rule 1 (distinct variables in a clause): " + name + " repeats variable " +
                         std::to_string(v) + ": " + literals(c));
  }
  for (int l : c)
    if ((l > 0) != (c[0] > 0))
      throw InputError(where + "rule 2 (monotone: all literals positive or all negative): " + name +
                       " mixes signs: " + literals(c));
}

void validate_located(const Formula& f, const std::vector<int>& lines, int p_line, const std::string& where) {
  if (f.num_vars < 0) throw InputError(where + "negative variable count " + std::to_string(f.num_vars));
  if (!f.order.empty()) {
    if (f.order.size() != static_cast<std::size_t>(f.num_vars))
      throw InputError(where + "malformed order: it lists " + std::to_string(f.order.size()) +
                       " variables, the formula has " + std::to_string(f.num_vars));
    std::vector<bool> seen(static_cast<std::size_t>(f.num_vars) + 1, false);
    for (std::size_t p = 0; p < f.order.size(); ++p) {
      const int v = f.order[p];
      if (v < 1 || v > f.num_vars)
        throw InputError(where + "malformed order: entry " + std::to_string(p + 1) + " is " + std::to_string(v) +
                         ", outside 1.." + std::to_string(f.num_vars));
      if (seen[v]) throw InputError(where + "malformed order: variable " + std::to_string(v) + " is listed twice");
      seen[v] = true;
    }
  }
  // Rules 1 and 2, clause by clause in file order.
  for (std::size_t i = 0; i < f.clauses.size(); ++i) check_clause(f, i, lines, where);
  // Rule 3 (only meaningful for files; a formula built in code has no p line).
  (void)p_line;
  // Rule 4: every pair on a side is compatible.
  const auto legs = clause_legs(f);
  for (std::size_t i = 0; i < legs.size(); ++i)
    for (std::size_t j = i + 1; j < legs.size(); ++j)
      if (legs[i].positive == legs[j].positive && !compatible(legs[i].at, legs[j].at))
        throw InputError(where + "rule 4 (no crossing on a side): " + std::string(legs[i].positive ? "positive" : "negative") +
                         " " + clause_name(i, lines) + " [" + literals(f.clauses[i]) + "] and " + clause_name(j, lines) +
                         " [" + literals(f.clauses[j]) + "] cross: neither span lies inside a single gap of the other");
}

}  // namespace detail

void validate(const Formula& f) { detail::validate_located(f, {}, 0, ""); }

Formula parse(std::string_view text, std::string_view source) {
  // Messages read "file:LINE: ..." or "file: ..." (no line), as compilers do.
  const std::string src(source);
  const std::string where = src.empty() ? std::string() : src + ": ";
  Formula f;
  std::vector<int> lines;  // line of the first literal of each clause
  int p_line = 0, order_line = 0;
  long long declared_clauses = 0;
  std::vector<int> current;
  int current_line = 0;
  bool any_content = false;

  std::size_t start = 0;
  int lineno = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    // Comments are carried into JSON outputs, so every line must be UTF-8
    // (the same rule in every command that reads a formula).
    if (const std::size_t bad = input::first_invalid_utf8(line); bad != std::string_view::npos) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(line[bad]));
      throw InputError(loc(src, lineno) + "syntax: not valid UTF-8 (byte " + hex + " at column " +
                       std::to_string(bad + 1) + ")");
    }
    const auto tok = split_ws(line);
    if (!tok.empty()) {
      any_content = true;
      if (tok[0] == "c") {
        if (tok.size() >= 2 && tok[1] == "mpsat-order") {
          if (order_line) throw InputError(loc(src, lineno) + "malformed order line: a second order line (the first is line " + std::to_string(order_line) + ")");
          order_line = lineno;
          for (std::size_t k = 2; k < tok.size(); ++k) {
            long long v;
            if (!to_int(tok[k], v))
              throw InputError(loc(src, lineno) + "malformed order line: '" + std::string(tok[k]) + "' is not a variable number");
            f.order.push_back(static_cast<int>(v));
          }
        } else {
          // Keep the comment text after "c " as written.
          std::size_t k = line.find('c') + 1;
          if (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
          f.comments.emplace_back(line.substr(k));
        }
      } else if (tok[0] == "p") {
        if (p_line) throw InputError(loc(src, lineno) + "syntax: a second p line (the first is line " + std::to_string(p_line) + ")");
        if (!current.empty() || !f.clauses.empty())
          throw InputError(loc(src, lineno) + "syntax: the p line must come before the clauses");
        long long n, m;
        if (tok.size() != 4 || tok[1] != "cnf" || !to_int(tok[2], n) || !to_int(tok[3], m) || n < 0 || m < 0)
          throw InputError(loc(src, lineno) + "syntax: expected 'p cnf <variables> <clauses>' with two non-negative integers, got '" + std::string(line) + "'");
        if (n > kMaxVars)
          throw InputError(loc(src, lineno) + "syntax: the p line declares " + std::to_string(n) +
                           " variables; this toolkit accepts at most " + std::to_string(kMaxVars));
        p_line = lineno;
        f.num_vars = static_cast<int>(n);
        declared_clauses = m;
      } else {
        if (!p_line) throw InputError(loc(src, lineno) + "syntax: clause data before the 'p cnf N M' line");
        for (auto t : tok) {
          long long x;
          if (!to_int(t, x)) throw InputError(loc(src, lineno) + "syntax: garbage token '" + std::string(t) + "' (expected an integer literal)");
          if (x == 0) {
            f.clauses.push_back(current);
            lines.push_back(current_line ? current_line : lineno);
            current.clear();
            current_line = 0;
          } else {
            if (current.empty()) current_line = lineno;
            if (current.size() >= 64)
              throw InputError(loc(src, current_line) + "rule 1 (1 to 3 literals per clause): clause " + std::to_string(f.clauses.size() + 1) + " has more than 64 literals");
            current.push_back(static_cast<int>(x));
          }
        }
      }
    }
    if (end == text.size()) break;
    start = end + 1;
  }
  if (!any_content) throw InputError(where + "syntax: empty file (expected a 'p cnf N M' line)");
  if (!p_line) throw InputError(where + "syntax: no 'p cnf N M' line");
  if (!current.empty())
    throw InputError(loc(src, current_line) + "syntax: clause " + std::to_string(f.clauses.size() + 1) + " is not terminated by 0");
  if (order_line && f.order.size() != static_cast<std::size_t>(f.num_vars))
    throw InputError(loc(src, order_line) + "malformed order line: it lists " + std::to_string(f.order.size()) +
                     " variables, the p line (line " + std::to_string(p_line) + ") declares " + std::to_string(f.num_vars));
  if (order_line) {
    try {
      Formula only_order;
      only_order.num_vars = f.num_vars;
      only_order.order = f.order;
      detail::validate_located(only_order, {}, 0, "");
    } catch (const InputError& e) {
      throw InputError(loc(src, order_line) + e.what());
    }
  }
  // Rules 1 and 2 come before rule 3 so that a clause split wrongly (for
  // example "1 2 3 4 0") is reported as what it is.
  {
    // Rules 1, 2 only: validate each clause alone (no rule 4 interactions).
    for (std::size_t i = 0; i < f.clauses.size(); ++i) detail::check_clause(f, i, lines, where);
  }
  if (static_cast<long long>(f.clauses.size()) != declared_clauses)
    throw InputError(loc(src, p_line) + "rule 3 (clause count matches the p line): the p line declares " +
                     std::to_string(declared_clauses) + " clauses, the file has " + std::to_string(f.clauses.size()));
  detail::validate_located(f, lines, p_line, where);
  return f;
}

Formula read_file(const std::string& path) { return parse(input::read_file(path), path); }

std::string to_dimacs(const Formula& f) {
  std::string s;
  for (const auto& c : f.comments) {
    std::string t = c;
    for (char& ch : t)
      if (ch == '\n' || ch == '\r') ch = ' ';
    s += "c";
    if (!t.empty()) s.append(" ").append(t);
    s += "\n";
  }
  s += "c mpsat-order";
  if (f.order.empty()) {
    for (int v = 1; v <= f.num_vars; ++v) s.append(" ").append(std::to_string(v));
  } else {
    for (int v : f.order) s.append(" ").append(std::to_string(v));
  }
  s += "\np cnf " + std::to_string(f.num_vars) + " " + std::to_string(f.clauses.size()) + "\n";
  for (const auto& c : f.clauses) s += literals(c) + "\n";
  return s;
}

}  // namespace crp::mpsat
