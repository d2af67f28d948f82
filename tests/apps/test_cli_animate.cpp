// animation.html in a real browser: `pemo solve` writes it, `pemo animate` redraws it, and
// headless Chromium (a listed dependency, so its absence fails) opens it from disk, runs it
// without errors and draws a robot that moves with the time in the URL.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pemo/core/atomic_file.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pemo::test::CommandResult;
using pemo::test::runCommand;
using pemo::test::runPemo;

const fs::path kSource(PEMO_SOURCE_DIR);

// What the page wrote into <body> after its first frame.
struct PageState {
  std::string status;
  long robotPixels = -1;
  double x = -1, y = -1;  ///< centre of the robot's pixels, fractions of the width and height
  std::string log;        ///< the browser's stderr
};

std::string attribute(const std::string& dom, const std::string& name) {
  const auto at = dom.find(name + "=\"");
  if (at == std::string::npos) return "";
  const auto start = at + name.size() + 2;
  return dom.substr(start, dom.find('"', start) - start);
}

class CliAnimate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("pemo_cli_animate_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }

  // One headless Chromium run, bounded by `timeout`; software WebGL (SwiftShader).
  static CommandResult chromium(const fs::path& page, const std::string& hash,
                                const std::vector<std::string>& action) {
    std::vector<std::string> args = {"60",
                                     "chromium",
                                     "--headless=new",
                                     "--no-sandbox",
                                     "--use-angle=swiftshader",
                                     "--enable-unsafe-swiftshader",
                                     "--user-data-dir=" + (dir / "profile").string(),
                                     "--window-size=640,420",
                                     "--hide-scrollbars",
                                     "--virtual-time-budget=1000",
                                     "--enable-logging=stderr",
                                     "--v=0",
                                     "--no-first-run",
                                     "--disable-extensions",
                                     "--disable-background-networking"};
    args.insert(args.end(), action.begin(), action.end());
    args.push_back("file://" + fs::absolute(page).string() + hash);
    // No D-Bus in a test environment; without this Chromium waits for it.
    return runCommand("env", [&] {
      std::vector<std::string> all = {"DBUS_SESSION_BUS_ADDRESS=disabled:", "timeout"};
      all.insert(all.end(), args.begin(), args.end());
      return all;
    }());
  }

  // The page's state after its first frame; with `screenshot`, also a PNG of it.
  static PageState open(const fs::path& page, const std::string& hash,
                        const std::string& screenshot = "") {
    std::vector<std::string> action = {"--dump-dom"};
    if (!screenshot.empty()) action.push_back("--screenshot=" + screenshot);
    const auto r = chromium(page, hash, action);
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    PageState s;
    s.log = r.err;
    s.status = attribute(r.out, "data-status");
    const std::string pixels = attribute(r.out, "data-robot-pixels");
    if (!pixels.empty()) s.robotPixels = std::stol(pixels);
    const std::string center = attribute(r.out, "data-robot-center");
    if (!center.empty()) {
      s.x = std::stod(center);
      s.y = std::stod(center.substr(center.find(',') + 1));
    }
    return s;
  }

  static void expectClean(const PageState& s) {
    EXPECT_EQ(s.status, "ready");
    // Page errors and console messages show in Chromium's log as CONSOLE lines.
    EXPECT_EQ(s.log.find("CONSOLE"), std::string::npos) << s.log;
    EXPECT_EQ(s.log.find("Uncaught"), std::string::npos) << s.log;
  }

  // The JSON the page carries.
  static json pageData(const fs::path& page) {
    const std::string html = pemo::readTextFile(page.string(), 64u << 20);
    const std::string open = "<script id=\"pemo-data\" type=\"application/json\">";
    const auto start = html.find(open) + open.size();
    return json::parse(html.substr(start, html.find("</script>", start) - start));
  }

  static inline fs::path dir;
};

TEST_F(CliAnimate, SolvedArmPlaysInABrowser) {
  const auto out = dir / "arm";
  const auto solved =
      runPemo({"solve", (kSource / "examples/humanoid_arm/joint_load.yaml").string(), "--out",
               out.string(), "--every", "0"});
  ASSERT_EQ(solved.exitStatus, 0) << solved.err;
  const auto page = out / "animation.html";
  ASSERT_TRUE(fs::exists(page));
  EXPECT_LT(fs::file_size(page), 3u << 20);
  const json data = pageData(page);
  EXPECT_EQ(data["joints"].size(), 3u);
  EXPECT_EQ(data["poses"].size(), 7u * 3u * data["frames"].get<std::size_t>());
  EXPECT_GE(data["parts"].size(), 3u);  // the arm has no <visual>: one capsule per link at least

  const auto shot0 = (dir / "t0.png").string(), shot1 = (dir / "t1.png").string();
  const PageState start = open(page, "#t=0", shot0);
  const PageState later = open(page, "#t=1.4", shot1);
  expectClean(start);
  expectClean(later);
  // Not blank: the arm covers a fair part of the picture, and it has moved.
  EXPECT_GT(start.robotPixels, 2000);
  EXPECT_GT(later.robotPixels, 2000);
  EXPECT_GT(std::hypot(start.x - later.x, start.y - later.y), 0.02)
      << start.x << "," << start.y << " vs " << later.x << "," << later.y;

  // The screenshots at those times differ.
  ASSERT_TRUE(fs::exists(shot0) && fs::exists(shot1));
  EXPECT_NE(pemo::readTextFile(shot0), pemo::readTextFile(shot1));

  // pemo animate redraws the same page from the folder alone.
  const auto again = dir / "again.html";
  const auto r = runPemo({"animate", out.string(), "--out", again.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(pageData(again), data);
}

// A summary.json written by hand (a straight line in joint space) for a robot whose URDF names
// package:// meshes.
fs::path handMadeSolution(const fs::path& dir, const std::string& urdf,
                          const std::vector<std::string>& joints, double tf) {
  fs::create_directories(dir);
  json coefficients = json::object(), actuators = json::object(), torque = json::array();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    coefficients[joints[j]] = {0.0, 0.6 + 0.2 * static_cast<double>(j)};
    actuators[joints[j]] = {{"rotor_inertia", 0.0}, {"gear_ratio", 1.0}};
    torque.push_back(nullptr);
  }
  const json summary = {
      {"problem", "line"},
      {"solver", "none"},
      {"urdf", (kSource / "tests/data/robots" / urdf).string()},
      {"joints", joints},
      {"locked", json::object()},
      {"gravity", {0.0, 0.0, -9.81}},
      {"actuators", actuators},
      {"limits", {{"torque", torque}}},
      {"degree", 1},
      {"final_time", tf},
      {"spline", {{"knots", {0.0, 0.0, 1.0, 1.0}}, {"coefficients", coefficients}}}};
  std::ofstream(dir / "summary.json") << summary.dump(2);
  return dir;
}

TEST_F(CliAnimate, RobotWithoutItsMeshesIsDrawnAsCapsules) {
  const auto out = handMadeSolution(dir / "ur5", "ur5_robot.urdf",
                                    {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                     "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"},
                                    2.0);
  const auto r = runPemo({"animate", out.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const auto page = out / "animation.html";
  const json data = pageData(page);
  int capsules = 0;
  for (const auto& part : data["parts"]) capsules += part["type"] == "capsule";
  EXPECT_GE(capsules, 5);
  EXPECT_TRUE(data["meshes"].empty());
  const PageState s = open(page, "#t=1");
  expectClean(s);
  EXPECT_GT(s.robotPixels, 1000);
}

// A binary STL: one triangle.
void writeStl(const fs::path& path, float size) {
  fs::create_directories(path.parent_path());
  std::string bytes(80, ' ');
  const std::uint32_t count = 1;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  const float triangle[12] = {0, 0, 1, 0, 0, 0, size, 0, 0, 0, size, 0};
  bytes.append(reinterpret_cast<const char*>(triangle), sizeof triangle);
  bytes.append(2, '\0');
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST_F(CliAnimate, PackageMeshesAreFoundThroughTheSearchPath) {
  const auto out =
      handMadeSolution(dir / "pendulum", "double_pendulum.urdf", {"joint1", "joint2"}, 1.0);
  const auto meshes = dir / "packages/example-robot-data/robots/double_pendulum_description/meshes";
  for (const char* name : {"base_link.stl", "link1.stl", "link2.stl"})
    writeStl(meshes / name, 0.1f);
  // The root may also be the package folder itself.
  const auto r = runPemo(
      {"animate", out.string(), "--package-path", (dir / "packages/example-robot-data").string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const json data = pageData(out / "animation.html");
  EXPECT_EQ(data["meshes"].size(), 3u);
  int meshParts = 0, capsules = 0;
  for (const auto& part : data["parts"]) {
    meshParts += part["type"] == "mesh";
    capsules += part["type"] == "capsule";
  }
  EXPECT_EQ(meshParts, 3);
  EXPECT_EQ(capsules, 0);
  // Without the search path the same robot falls back to capsules.
  ASSERT_EQ(runPemo({"animate", out.string()}).exitStatus, 0);
  EXPECT_TRUE(pageData(out / "animation.html")["meshes"].empty());
}

TEST_F(CliAnimate, MissingFolderExitsTwo) {
  const auto r = runPemo({"animate", (dir / "nowhere").string()});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_EQ(pemo::test::lineCount(r.err), 1) << r.err;
}

}  // namespace
