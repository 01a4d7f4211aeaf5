// Tests of the Cairo drawing of an MPSAT embedding (paper Fig. 4): SVG, PNG
// and PDF files are written with real content, the drawing grows with the
// nesting depth, and a bad output name is a usage error.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace crp::mpsat;
namespace fs = std::filesystem;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("render: Fig. 4 as SVG, PNG and PDF", "[mpsat][render]") {
  const auto f = read_file(std::string(CRP_SOURCE_DIR) + "/instances/data/fig4.cnf");
  const std::string dir = std::string(CRP_TEST_TMP) + "/mpsat_render";
  fs::create_directories(dir);
  render(f, dir + "/fig4.svg");
  render(f, dir + "/fig4.png");
  render(f, dir + "/fig4.pdf");
  const std::string svg = slurp(dir + "/fig4.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  // Boxes, bars, legs and glyphs each add elements.
  CHECK(std::count(svg.begin(), svg.end(), '\n') > 20);
  const std::string png = slurp(dir + "/fig4.png");
  REQUIRE(png.size() > 1000);
  CHECK(png.substr(1, 3) == "PNG");
  CHECK(slurp(dir + "/fig4.pdf").substr(0, 5) == "%PDF-");
}

TEST_CASE("render: the height of the drawing follows the nesting depth", "[mpsat][render]") {
  const std::string dir = std::string(CRP_TEST_TMP) + "/mpsat_render";
  fs::create_directories(dir);
  auto png_height = [&](const Formula& f) {
    render_png(f, dir + "/h.png");
    const std::string png = slurp(dir + "/h.png");
    REQUIRE(png.size() > 24);
    // IHDR: width and height are big-endian at bytes 16..23.
    auto be = [&](std::size_t o) {
      return (static_cast<unsigned char>(png[o]) << 24) | (static_cast<unsigned char>(png[o + 1]) << 16) |
             (static_cast<unsigned char>(png[o + 2]) << 8) | static_cast<unsigned char>(png[o + 3]);
    };
    return be(20);
  };
  const auto flat = png_height(parse("p cnf 4 2\n1 2 0\n3 4 0\n"));
  const auto deep = png_height(parse("p cnf 4 3\n2 3 0\n1 2 3 0\n1 4 0\n"));
  CHECK(deep > flat);
}

TEST_CASE("render: errors", "[mpsat][render]") {
  const auto f = parse("p cnf 2 1\n1 2 0\n");
  CHECK_THROWS_AS(render(f, std::string(CRP_TEST_TMP) + "/x.bmp"), crp::UsageError);
  CHECK_THROWS_AS(render_svg(f, std::string(CRP_TEST_TMP) + "/no/such/dir/x.svg"), crp::InputError);
  CHECK_THROWS_AS(render_png(f, std::string(CRP_TEST_TMP) + "/no/such/dir/x.png"), crp::InputError);
  // Too wide for a PNG surface: a clear input error, not a crash.
  GenSpec g;
  g.vars = 400;
  g.clauses = 10;
  CHECK_THROWS_WITH(render_png(generate(g), std::string(CRP_TEST_TMP) + "/wide.png"), Catch::Matchers::Contains("use .svg"));
}
