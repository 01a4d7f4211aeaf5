// Monotone planar 3-SAT (MPSAT) formulas: the input of the NP-hardness
// reduction (paper Section 4.1, Fig. 4; file contract: docs/mpsat.md, after
// the shared spec mpsat.md). Reader/writer for DIMACS plus the
// `c mpsat-order` line, validation of every MPSAT rule, the embedding the
// reduction reads (clause heights, leg orders, leftmost connections), and
// seeded generators.
#pragma once

#include <crp/error.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace crp::mpsat {

struct Formula {
  int num_vars = 0;
  std::vector<std::vector<int>> clauses;  // DIMACS literals, as written
  std::vector<int> order;                 // order[p] = variable at position p (size num_vars; empty = identity)
  std::vector<std::string> comments;      // comment lines other than the order line, without "c "
};

// Parses DIMACS + order line. Syntax errors and every MPSAT rule violation
// throw InputError naming the rule and the line or clauses involved.
Formula parse(std::string_view text, std::string_view source = "");
Formula read_file(const std::string& path);
std::string to_dimacs(const Formula& f);  // always writes the order line

// Throws InputError if `f` breaks an MPSAT rule (for formulas built in code).
void validate(const Formula& f);

// The planar embedding (variables on a line, positive clauses above,
// negative below), as data for the reduction and the renderer. Clause
// indices are 0-based. Leg order at a variable, left to right, on both
// sides: clauses ending there (inner first), unit clauses (by index), the
// clause having it as middle leg, clauses starting there (outer first).
// Ties: a 3-clause is inside the 2-clause with the same span; of duplicate
// 2-clauses the lower index is inner. docs/mpsat.md has the details.
struct Embedding {
  std::vector<int> position;                // position[v], v in 1..N (index 0 unused)
  std::vector<bool> positive;               // per clause
  std::vector<int> height;                  // per clause: nesting depth, 1 = innermost
  // legs[v]: clause indices attached to v on one side, left to right.
  std::vector<std::vector<int>> pos_legs;   // index 0 unused
  std::vector<std::vector<int>> neg_legs;
  std::vector<int> leftmost_pos;            // clause index or -1, per variable
  std::vector<int> leftmost_neg;
};
Embedding embed(const Formula& f);  // f must be valid

// ------------------------------------------------------- generators ---
struct GenSpec {
  int vars = 5;
  int clauses = 5;
  double p1 = 0.1, p2 = 0.3, p3 = 0.6;  // clause-size mix (normalised)
  bool planted = false;                 // satisfiable by construction
  std::uint64_t seed = 1;
  // Added fields (keep at the end): the largest distance, in order
  // positions, between a clause's first and last leg (0 = no limit).
  int window = 0;
  bool random_order = false;  // shuffle the order line (default: identity)
};

// What generate() actually did, for the comment lines it writes.
struct GenReport {
  std::vector<bool> planted;   // planted[v] (index 0 unused); empty unless planted
  int shrunk = 0;              // clauses whose drawn size could not be placed
};
Formula generate(const GenSpec& spec, GenReport* report);
Formula generate(const GenSpec& spec);  // always a valid MPSAT formula

// Every valid formula with vars <= max_vars and clauses <= max_clauses,
// up to clause order (see docs/mpsat.md for what else is skipped).
std::vector<Formula> enumerate(int max_vars, int max_clauses);

// ------------------------------------------------- small helpers ---
// Sorted order positions of clause i's variables (its legs, left to
// right). Variables must be in 1..num_vars.
std::vector<int> leg_positions(const Formula& f, std::size_t clause);

// Compatibility of two same-side clauses given their sorted leg positions
// (spec rule 4): the span of one lies inside a single gap of the other.
bool compatible(const std::vector<int>& legs_a, const std::vector<int>& legs_b);

// --------------------------------------------------------- drawing ---
// Draws the embedding in the style of the paper's Fig. 4 with Cairo:
// variables as boxes on a line in order, positive clauses above, negative
// below, bars at their heights, legs in leg order. render() picks the
// format from the extension of `path` (.svg, .png or .pdf).
void render_svg(const Formula& f, const std::string& path);
void render_png(const Formula& f, const std::string& path);
void render(const Formula& f, const std::string& path);

}  // namespace crp::mpsat
