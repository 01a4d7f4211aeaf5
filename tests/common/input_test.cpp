// Tests of the input guards every reader uses (common/include/crp/input.hpp;
// docs/formats.md, "Limits"): non-regular files, oversized files and deeply
// nested JSON are InputErrors before any data is built, and error messages
// quote only a short prefix of a bad value. Also through the data layer's
// readers (crp-abstract, MPSAT), which must not crash on a 300,000-deep value.
#include <crp/input.hpp>
#include <crp/model.hpp>
#include <crp/mpsat.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>

using namespace crp;

namespace {

std::string tmp(const std::string& name) {
  std::filesystem::create_directories(std::string(CRP_TEST_TMP) + "/input");
  return std::string(CRP_TEST_TMP) + "/input/" + name;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

TEST_CASE("read_file rejects directories, FIFOs and oversized files", "[input]") {
  const std::string dir = tmp("a-directory");
  std::filesystem::create_directories(dir);
  CHECK(message_of([&] { input::read_file(dir); }).find("is a directory") != std::string::npos);

  const std::string fifo = tmp("a-fifo");
  std::filesystem::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(message_of([&] { input::read_file(fifo); }).find("not a regular file") != std::string::npos);

  const std::string big = tmp("big.txt");
  write(big, std::string(1000, 'x'));
  CHECK(input::read_file(big).size() == 1000);
  CHECK(message_of([&] { input::read_file(big, 999); }).find("file too large (1000 bytes; the limit is 999)") !=
        std::string::npos);
  CHECK(message_of([&] { input::read_file(tmp("missing.json")); }).find("cannot open file") != std::string::npos);
}

TEST_CASE("parse_json rejects nesting beyond the limit while parsing", "[input]") {
  CHECK(input::parse_json(nested(input::kMaxJsonDepth), "x").is_array());
  CHECK(message_of([] { input::parse_json(nested(input::kMaxJsonDepth + 1), "x.json"); }) ==
        "x.json: (document): nesting deeper than 256 levels of arrays and objects");
  // 300,000 levels: rejected without recursion (no stack overflow).
  CHECK(message_of([] { input::parse_json(nested(300000), "deep.json"); }).find("nesting deeper") !=
        std::string::npos);
}

TEST_CASE("quote cuts long values to a short prefix", "[input]") {
  CHECK(input::quote("short") == "short");
  const std::string q = input::quote(std::string(4'000'000, 'a'));
  CHECK(q.size() < 100);
  CHECK(q.find("(4000000 characters)") != std::string::npos);
  // Invalid UTF-8 inside a JSON string is replaced, not thrown.
  nlohmann::json bad = std::string("\xff\xfe");
  CHECK_NOTHROW(input::quote_value(bad));
}

TEST_CASE("the crp-abstract and MPSAT readers reject deep or non-regular inputs", "[input]") {
  const std::string deep = tmp("deep-meta.json");
  write(deep, R"({"format":"crp-abstract","version":1,"exits":["M"],"start":"M","objects":[],"meta":)" +
                  nested(300000) + "}");
  CHECK(message_of([&] { read_instance(deep); }).find("nesting deeper") != std::string::npos);
  const std::string dir = tmp("a-directory");
  CHECK(message_of([&] { read_instance(dir); }).find("is a directory") != std::string::npos);
  CHECK(message_of([&] { mpsat::read_file(dir); }).find("is a directory") != std::string::npos);
  // A long bad value is quoted by its prefix only.
  const std::string longfmt = tmp("long-format.json");
  write(longfmt, R"({"format":")" + std::string(100000, 'z') + R"(","version":1})");
  const std::string msg = message_of([&] { read_instance(longfmt); });
  CHECK(msg.find("expected \"crp-abstract\"") != std::string::npos);
  CHECK(msg.size() < 300);
}

TEST_CASE("first_invalid_utf8 finds ill-formed sequences", "[input]") {
  CHECK(input::first_invalid_utf8("plain ascii") == std::string_view::npos);
  CHECK(input::first_invalid_utf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80") == std::string_view::npos);
  CHECK(input::first_invalid_utf8("caf\xe9") == 3);          // Latin-1 byte
  CHECK(input::first_invalid_utf8("\xc0\xaf") == 0);         // overlong
  CHECK(input::first_invalid_utf8("ab\xed\xa0\x80") == 2);   // surrogate
  CHECK(input::first_invalid_utf8("\xf4\x90\x80\x80") == 0); // above U+10FFFF
  CHECK(input::first_invalid_utf8("x\xe2\x82") == 1);        // truncated
}

TEST_CASE("the MPSAT reader rejects non-UTF-8 lines and huge declared counts", "[input]") {
  CHECK(message_of([] { mpsat::parse("c caf\xe9\np cnf 1 2\n1 0\n-1 0\n", "u.cnf"); }) ==
        "u.cnf:1: syntax: not valid UTF-8 (byte 0xE9 at column 6)");
  CHECK(mpsat::parse("c caf\xc3\xa9\np cnf 1 2\n1 0\n-1 0\n", "ok.cnf").comments.at(0) == "caf\xc3\xa9");
  CHECK(message_of([] { mpsat::parse("p cnf 1000000 2\n1 0\n-1 0\n", "big.cnf"); })
            .find("declares 1000000 variables; this toolkit accepts at most 100000") != std::string::npos);
}
