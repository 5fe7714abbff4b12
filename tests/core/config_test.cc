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
  // yaml-cpp would answer with the first of a repeated key's values: an error at the second,
  // in a nested mapping too.
  EXPECT_THAT(errorOf([&] { Config::parse("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
              HasSubstr("d.yaml:3: key 'a' is there twice"));
  EXPECT_THAT(errorOf([&] { Config::parse("s:\n  - {k: 1, k: 2}\n", "n.yaml"); }),
              HasSubstr("n.yaml:2: key 'k' is there twice"));
  // A key that is a list (a stray comma in a flow mapping: the fuzzer's find) names nothing.
  EXPECT_THAT(errorOf([&] { Config::parse("p: {position:, [0.7, 0]}\n", "k.yaml"); }),
              HasSubstr("k.yaml:1: a key must be a name"));
}

TEST(ConfigOverride, SplitsAtTheFirstEqualsSign) {
  const ConfigOverride o = parseOverride("camera.noise=a=b");
  EXPECT_EQ(o.key, "camera.noise");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_THAT(errorOf([] { parseOverride("physics.time_step"); }), HasSubstr("KEY.PATH=VALUE"));
  EXPECT_THAT(errorOf([] { parseOverride("=3"); }), HasSubstr("must be given"));
  EXPECT_THAT(errorOf([] { parseOverride("physics..x=3"); }), HasSubstr("empty section name"));
}

TEST(ConfigOverride, ReachesANestedKeyAndMakesTheSectionsOnTheWay) {
  const Config file =
      Config::parse("physics:\n  time_step: 0.004\n  left: {substeps: 1}\n", "e.yaml");
  const Config c = file.withOverrides({parseOverride("physics.left.substeps=3"),
                                       parseOverride("hand.max_tension=25"),
                                       parseOverride("placement.position=[0.5, 0.1]")});
  EXPECT_EQ(c.section("physics").section("left").integer("substeps", 0), 3);
  EXPECT_DOUBLE_EQ(c.section("physics").number("time_step"), 0.004);  // untouched
  EXPECT_DOUBLE_EQ(c.section("hand").number("max_tension"), 25.0);
  EXPECT_EQ(c.section("placement").numbers("position", 2), (std::vector<double>{0.5, 0.1}));
  // The file's own keys keep the lines their messages name.
  EXPECT_THAT(c.section("physics").where("time_step"),
              HasSubstr("e.yaml:2: key 'physics.time_step'"));
  EXPECT_EQ(c.section("hand").where("max_tension"), "--set 'hand.max_tension'");
  // The file's own tree is not changed.
  EXPECT_EQ(file.section("physics").section("left").integer("substeps", 0), 1);
  EXPECT_FALSE(file.has("hand"));
}

TEST(ConfigOverride, ErrorsNameTheOverrideAndTheNearestKey) {
  const Config c = Config::parse("physics:\n  time_step: 0.004\n", "e.yaml")
                       .withOverrides({parseOverride("physics.solver_iteratons=20"),
                                       parseOverride("physics.time_step=fast")});
  EXPECT_THAT(errorOf([&] {
                c.section("physics").allowOnly({"solver_iterations", "time_step"});
              }),
              HasSubstr("--set unknown key 'physics.solver_iteratons' (did you mean "
                        "'physics.solver_iterations'?"));
  EXPECT_THAT(errorOf([&] { c.section("physics").number("time_step"); }),
              HasSubstr("--set 'physics.time_step': expected a finite number"));
  // A section that only --set made is --set's, not line 0 of the file.
  EXPECT_THAT(errorOf([&] {
                c.withOverrides({parseOverride("morphologyy.hand.fingers=3")})
                    .allowOnly({"physics", "morphology"});
              }),
              HasSubstr("--set unknown key 'morphologyy' (did you mean 'morphology'?"));
  EXPECT_THAT(errorOf([&] { c.withOverrides({parseOverride("physics.time_step.x=1")}); }),
              HasSubstr("'physics.time_step' is a value, not a section"));
  EXPECT_THAT(errorOf([&] { c.withOverrides({parseOverride("a=[1, 2")}); }),
              HasSubstr("not valid YAML"));
  // A key inside a mapping set whole is the override's too.
  const Config whole = c.withOverrides({parseOverride("judge={hold_time: soon}")});
  EXPECT_THAT(errorOf([&] { whole.section("judge").number("hold_time"); }),
              HasSubstr("--set 'judge.hold_time': expected a finite number"));
}

}  // namespace
}  // namespace orangesim
