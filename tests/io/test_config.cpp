// Strict config reading: unknown, duplicate, missing and mistyped keys are InputErrors
// that name the key and the line.
#include <gtest/gtest.h>

#include "io/config.h"

using braid::Config;
using braid::InputError;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, ReadsTypedValuesAndChildren) {
  Config c = Config::parse("a_mm: 2.5\nn: 3\nsub:\n  name: helix\n  v: [1, 2, 3]\n", "t.yaml");
  EXPECT_DOUBLE_EQ(c.positive("a_mm"), 2.5);
  EXPECT_EQ(c.get<int>("n"), 3);
  Config s = c.child("sub");
  EXPECT_EQ(s.choice("name", {"straight", "helix"}), "helix");
  EXPECT_EQ(s.numbers("v", 3).size(), 3u);
  EXPECT_NO_THROW(c.check_unused());
}

TEST(Config, UnknownKeyIsNamedWithLine) {
  Config c = Config::parse("a_mm: 1\nsub:\n  b: 2\n  typo_mm: 3\n", "t.yaml");
  c.get<double>("a_mm");
  c.child("sub").get<double>("b");
  const std::string m = message_of([&] { c.check_unused(); });
  EXPECT_NE(m.find("sub.typo_mm"), std::string::npos) << m;
  EXPECT_NE(m.find("line 4"), std::string::npos) << m;
}

TEST(Config, DuplicateKeyRejected) {
  const std::string m = message_of([] { Config::parse("a: 1\nb: 2\na: 3\n", "dup.yaml"); });
  EXPECT_NE(m.find("duplicate key 'a'"), std::string::npos) << m;
  EXPECT_NE(m.find("dup.yaml"), std::string::npos) << m;
}

TEST(Config, MissingWrongTypeAndRange) {
  Config c = Config::parse("x: abc\nneg: -1\nsub:\n  k: 1\n", "t.yaml");
  EXPECT_NE(message_of([&] { c.get<double>("nothere"); }).find("'nothere'"), std::string::npos);
  EXPECT_NE(message_of([&] { c.get<double>("x"); }).find("expected a number"), std::string::npos);
  EXPECT_NE(message_of([&] { c.positive("neg"); }).find("must be > 0"), std::string::npos);
  EXPECT_NE(message_of([&] { c.child("sub").get<int>("m"); }).find("'sub.m'"), std::string::npos);
  EXPECT_NE(message_of([&] { c.choice("x", {"a", "b"}); }).find("one of {a, b}"), std::string::npos);
}

TEST(Config, SyntaxErrorHasLine) {
  const std::string m = message_of([] { Config::parse("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_NE(m.find("bad.yaml: YAML syntax error at line"), std::string::npos) << m;
}

TEST(Config, ListItemsTrackUsage) {
  Config c = Config::parse("rods:\n  - n: 1\n  - n: 2\n    extra: 5\n", "t.yaml");
  for (const auto& r : c.items("rods")) r.get<int>("n");
  const std::string m = message_of([&] { c.check_unused(); });
  EXPECT_NE(m.find("rods[1].extra"), std::string::npos) << m;
}
