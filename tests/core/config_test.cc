#include "core/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"

namespace orangesim {
namespace {

using orangesim::testing::errorOf;
using ::testing::HasSubstr;

TEST(Config, ReadsValuesWithDefaults) {
  const Config c =
      Config::parse("a: 1.5\nn: 3\nflag: true\nname: x\nv: [1, 2, 3]\nsub:\n  k: 2\n", "t.yaml");
  EXPECT_DOUBLE_EQ(c.number("a"), 1.5);
  EXPECT_DOUBLE_EQ(c.number("missing", 7.0), 7.0);
  EXPECT_EQ(c.integer("n", 0), 3);
  EXPECT_TRUE(c.flag("flag", false));
  EXPECT_EQ(c.text("name"), "x");
  EXPECT_EQ(c.vector3("v"), Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(c.section("sub").number("k"), 2.0);
  EXPECT_DOUBLE_EQ(c.section("absent").number("k", 4.0), 4.0);
}

TEST(Config, ErrorsNameFileLineAndKey) {
  const Config c = Config::parse("a: 1\nb: hello\nsub:\n  k: [1, 2]\n", "s.yaml");
  EXPECT_THAT(errorOf([&] { c.number("b"); }),
              HasSubstr("s.yaml:2: key 'b': expected a finite number"));
  EXPECT_THAT(errorOf([&] { c.section("sub").vector3("k"); }),
              HasSubstr("s.yaml:4: key 'sub.k': expected a list of 3"));
  EXPECT_THAT(errorOf([&] { c.text("nope"); }), HasSubstr("key 'nope' is required"));
  EXPECT_THAT(errorOf([&] { c.allowOnly({"a", "sub"}); }), HasSubstr("s.yaml:2: unknown key 'b'"));
  // A typo names the key it most likely meant; a key like none of them does not.
  const Config typo = Config::parse("physics:\n  substep: 4\n  zzzzzzzz: 1\n", "t.yaml");
  EXPECT_THAT(errorOf([&] {
                typo.section("physics").allowOnly({"substeps", "time_step"});
              }),
              HasSubstr("unknown key 'physics.substep' (did you mean 'physics.substeps'? known: "
                        "substeps, time_step)"));
  const Config far = Config::parse("physics:\n  zzzzzzzz: 1\n", "f.yaml");
  EXPECT_THAT(errorOf([&] {
                far.section("physics").allowOnly({"substeps", "time_step"});
              }),
              HasSubstr("unknown key 'physics.zzzzzzzz' (known: substeps, time_step)"));
  EXPECT_THAT(errorOf([&] { Config::parse("a: [1, 2\n", "bad.yaml"); }), HasSubstr("bad.yaml:"));
  EXPECT_THAT(errorOf([&] { Config::parse("- 1\n- 2\n", "list.yaml"); }),
              HasSubstr("expected a mapping"));
  EXPECT_THAT(errorOf([&] { Config::load("/nonexistent.yaml"); }), HasSubstr("cannot open"));
  EXPECT_THAT(errorOf([&] { Config::parse("x: .nan\n", "n.yaml").number("x"); }),
              HasSubstr("finite"));
}

}  // namespace
}  // namespace orangesim
