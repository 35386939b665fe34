// The strict field reader every loader uses: what each kind of mistake says, where, and the
// documented-key bookkeeping the documentation tests rely on.
#include "hil/config/fields.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

namespace hil::config {
namespace {

constexpr std::array kOldForms{OldForm{"wheel_radius_m", "wheel_radius", "m"},
                               OldForm{"from_m", "from", "m"}};
constexpr FileKind kKind{"test file", "docs/test-file.md", kOldForms};

Fields parse(const std::string& text) { return Fields::parse(text, "t.yaml", kKind); }

template <class Read>
std::string error_of(const std::string& text, Read read) {
  try {
    Fields root = parse(text);
    read(root);
  } catch (const FileError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(Fields, ValuesAreReadWithTheirUnitsAndDefaults) {
  Fields root = parse("chassis:\n  wheel_radius: 37.5 mm\n  mass: 2 kg\nname: robot\nstep: 1 ms\n");
  Fields chassis = root.child("chassis");
  EXPECT_EQ(chassis.quantity("wheel_radius", "m", Range::positive), 0.0375);
  EXPECT_EQ(chassis.quantity("mass", "kg", Range::positive, 1.0), 2.0);
  EXPECT_EQ(chassis.quantity("length", "m", Range::positive, 0.22), 0.22);
  chassis.finish();
  EXPECT_EQ(root.text("name"), "robot");
  EXPECT_EQ(root.whole_quantity("step", "us", 100, 1000), 1000);
  EXPECT_EQ(root.number("ratio", Range::positive, 50.0), 50.0);
  root.finish();
}

TEST(Fields, ErrorsNameFileLineColumnAndKey) {
  EXPECT_EQ(error_of("chassis:\n  mass: -2 kg\n",
                     [](Fields& r) { (void)r.child("chassis").quantity("mass", "kg", Range::positive); }),
            "t.yaml:2:9: chassis.mass: '-2 kg' is out of range; write a value > 0");
  EXPECT_EQ(error_of("a: 1\n", [](Fields& r) { (void)r.text("b"); }),
            "t.yaml:1:1: missing required key 'b'; add it (see docs/test-file.md)");
  EXPECT_EQ(error_of("port: 7\n", [](Fields& r) { (void)r.integer("port", 0, 3); }),
            "t.yaml:1:7: port: '7' is not a whole number in [0, 3]");
  EXPECT_EQ(error_of("step: 2.5 us\n", [](Fields& r) { (void)r.whole_quantity("step", "us", 0, 9); }),
            "t.yaml:1:7: step: '2.5 us' is not a whole number of us; round it");
  EXPECT_EQ(error_of("step: 2 s\n", [](Fields& r) { (void)r.whole_quantity("step", "us", 100, 1000); }),
            "t.yaml:1:7: step: '2 s' is out of range; write 100 to 1000 us");
  EXPECT_EQ(error_of("on: yes\n", [](Fields& r) { (void)r.boolean("on"); }),
            "t.yaml:1:5: on: 'yes' is not a boolean; write true or false");
  EXPECT_EQ(error_of("kind: tank\n", [](Fields& r) { (void)r.choice("kind", {"differential", "mecanum"}); }),
            "t.yaml:1:7: kind: 'tank' is not one of: differential, mecanum");
  EXPECT_EQ(error_of("gain: 2 m\n", [](Fields& r) { (void)r.number("gain", Range::any); }),
            "t.yaml:1:7: gain: '2 m' is not a plain number; this key takes a number without unit");
  EXPECT_EQ(error_of("map: \"a\\0b\"\n", [](Fields& r) { (void)r.text("map"); }),
            "t.yaml:1:6: map: contains a control character; write it as plain printable text "
            "(check for a stray tab, NUL or carriage return)");
  EXPECT_EQ(error_of("chassis: 3\n", [](Fields& r) { (void)r.child("chassis"); }),
            "t.yaml:1:10: 'chassis' must be a mapping of keys (key: value); indent its keys under it");
  EXPECT_EQ(error_of("walls: [1]\n", [](Fields& r) { (void)r.items("walls"); }),
            "t.yaml:1:9: walls[0] must be a mapping (key: value)");
  EXPECT_EQ(error_of("a: [1, 2\n", [](Fields&) {}).substr(0, 29), "t.yaml:2:1: YAML syntax error");
  EXPECT_EQ(error_of("- 1\n", [](Fields&) {}),
            "t.yaml: a test file is a YAML mapping of 'key: value' lines; see docs/test-file.md");
}

TEST(Fields, PointsCarryAUnitOnEveryCoordinate) {
  Fields root = parse("from: [0.5 m, 120 cm]\n");
  EXPECT_EQ(root.quantities("from", "m", 2), (std::vector<double>{0.5, 1.2}));
  EXPECT_EQ(error_of("from: [0.5, 1.2]\n", [](Fields& r) { (void)r.quantities("from", "m", 2); }),
            "t.yaml:1:8: from[0]: '0.5' has no unit; write e.g. '1.5 m' (units: m, cm, mm)");
  EXPECT_EQ(error_of("from: 0.5 m\n", [](Fields& r) { (void)r.quantities("from", "m", 2); }),
            "t.yaml:1:7: from: must be a list of 2 values with units, e.g. [0.5 m, 1.2 m]");
}

TEST(Fields, AnUnknownKeySuggestsTheNearestAndListsTheKeys) {
  const std::string error = error_of("chassis:\n  kind: mecanum\n  wheel_raduis: 37.5 mm\n", [](Fields& r) {
    Fields chassis = r.child("chassis");
    (void)chassis.text("kind");
    (void)chassis.quantity("wheel_radius", "m", Range::positive, 0.0375);
    chassis.finish();
  });
  EXPECT_EQ(error,
            "t.yaml:3:3: unknown key 'chassis.wheel_raduis' (did you mean 'wheel_radius'?); the keys "
            "here: kind, wheel_radius (docs/test-file.md)");
  EXPECT_EQ(error_of("colour: red\n", [](Fields& r) { r.finish(); }),
            "t.yaml:1:1: unknown key 'colour'; nothing is read here (docs/test-file.md)");
}

TEST(Fields, AnOldFormKeyIsRefusedWithItsReplacementLine) {
  const auto read = [](Fields& r) {
    (void)r.quantity("wheel_radius", "m", Range::positive, 0.0375);
    if (r.has("from")) (void)r.quantities("from", "m", 2);
    r.accept("from");
    r.finish();
  };
  EXPECT_EQ(error_of("wheel_radius_m: 0.0375\n", read),
            "t.yaml:1:1: 'wheel_radius_m' is the old form; write 'wheel_radius: 0.0375 m'");
  EXPECT_EQ(error_of("walls:\n  from_m: [0.0, 1.2]\n", [&](Fields& r) {
              Fields walls = r.child("walls");
              read(walls);
            }),
            "t.yaml:2:3: 'from_m' is the old form; write 'from: [0.0 m, 1.2 m]'");
  // A required key written in the old form is that mistake, not a missing key.
  EXPECT_EQ(error_of("walls:\n  - {from_m: [0.5, 1]}\n",
                     [](Fields& r) { (void)r.items("walls").front().quantities("from", "m", 2); }),
            "t.yaml:2:6: 'from_m' is the old form; write 'from: [0.5 m, 1 m]'");
  EXPECT_EQ(error_of("radius_m: 2\n", [](Fields& r) { (void)r.quantity("wheel_radius", "m", Range::positive); }),
            "t.yaml:1:1: missing required key 'wheel_radius'; add it (see docs/test-file.md)");
  // Only where the new key is one this mapping reads: elsewhere it is just unknown.
  EXPECT_NE(error_of("from_m: [0, 0]\n", [](Fields& r) { r.finish(); }).find("unknown key 'from_m'"),
            std::string::npos);
}

TEST(Fields, DocumentedKeysFollowTheirDocumentedPaths) {
  Fields root = parse(
      "motors:\n  left: {port: 0}\nmission:\n  - drive: {speed: 1}\nlink: {sent: {min: 1}}\n");
  Fields motors = root.child("motors");
  (void)motors.child("left", "motors.<wheel>").integer("port", 0, 3);
  std::vector<Fields> mission = root.items("mission");
  (void)mission[0].child_as("drive", "step").number("speed", Range::positive);
  (void)root.child("link").child_as("sent", "link.<counter>").integer("min", 0, 9);
  root.document("faults");
  EXPECT_EQ(root.accepted_keys(),
            (std::vector<std::string>{"faults", "link", "link.<counter>", "link.<counter>.min",
                                      "mission", "motors", "motors.<wheel>.port", "motors.left",
                                      "step", "step.speed"}));
}

TEST(Fields, ListsOfTextKeepWhereEachItemStands) {
  Fields root = parse("flags: [a,\n  b]\n");
  const std::vector<ListText> flags = root.texts("flags");
  ASSERT_EQ(flags.size(), 2U);
  EXPECT_EQ(flags[1].text, "b");
  EXPECT_EQ(flags[1].at.line, 2);
  EXPECT_EQ(error_of("x: 1\n", [](Fields& r) { r.fail_at({2, 3}, "bad"); }), "t.yaml:2:3: bad");
}

TEST(Fields, FilesThatCannotBeReadSaySo) {
  const auto load_error = [](const std::string& path) {
    try {
      (void)Fields::load(path, kKind);
    } catch (const FileError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(load_error("/nonexistent/t.yaml"),
            "/nonexistent/t.yaml: cannot open the test file; check the path (a relative path is "
            "resolved against the current directory or the file that names it)");
  EXPECT_EQ(load_error(HIL_BINARY_DIR), std::string(HIL_BINARY_DIR) +
                                            ": is a directory, not a test file; name the file itself");
}

TEST(Fields, DocumentsBuiltInCodeReadAsFilesWithoutLines) {
  const Value document{Value::Map{
      {"chassis", Value{Value::Map{{"wheel_radius", Value{std::string("37.5 mm")}},
                                   {"wheels", Value{std::int64_t{4}}}}}},
      {"gains", Value{Value::List{Value{Value::List{Value{0.5}, Value{2.0}}}}}},
      {"enabled", Value{true}},
      {"comment", Value{}}}};
  Fields root = Fields::from_value(document, "Bench() at mission.py:3", kKind);
  Fields chassis = root.child("chassis");
  EXPECT_EQ(chassis.quantity("wheel_radius", "m", Range::positive), 0.0375);
  EXPECT_EQ(chassis.integer("wheels", 2, 4), 4);
  EXPECT_EQ(root.number_rows("gains"), (std::vector<std::vector<double>>{{0.5, 2.0}}));
  EXPECT_TRUE(root.boolean("enabled"));
  EXPECT_TRUE(root.has("comment"));
  // The messages are a file's, at the source name instead of file:line:column.
  try {
    (void)chassis.quantity("wheels", "m", Range::positive);
    ADD_FAILURE() << "a count read as a length";
  } catch (const FileError& error) {
    EXPECT_STREQ(error.what(), "Bench() at mission.py:3: chassis.wheels: '4' has no unit; write "
                               "e.g. '1.5 m' (units: m, cm, mm)");
  }
  EXPECT_THROW((void)Fields::from_value(Value{std::string("30 cm")}, "code", kKind), FileError);
}

}  // namespace
}  // namespace hil::config
