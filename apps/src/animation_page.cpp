#include "animation_page.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <utility>

#include <nlohmann/json.hpp>

#include "mesh_files.hpp"
#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/kinematics.hpp"
#include "pemo/multibody/urdf_visuals.hpp"
#include "pemo/tasks/solution_samples.hpp"

namespace pemo::app {

namespace assets {
extern const char* const kThreeJs;
extern const char* const kOrbitControlsJs;
extern const char* const kAnimationHtml;
extern const char* const kAnimationViewerJs;
}  // namespace assets

namespace {

using multibody::LinkVisual;
using multibody::ShapeType;
using nlohmann::json;

// 0.01 mm and 1e-5 of a unit quaternion are below what a screen shows; fewer digits keep long
// motions small.
double rounded(double value) {
  return std::round(value * 1e5) / 1e5;
}

void appendPose(json& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond r(pose.linear());
  for (double v : {pose.translation().x(), pose.translation().y(), pose.translation().z(), r.x(),
                   r.y(), r.z(), r.w()})
    out.push_back(rounded(v));
}

json poseJson(const Eigen::Isometry3d& pose) {
  json out = json::array();
  appendPose(out, pose);
  return out;
}

json vec3(const Eigen::Vector3d& v) {
  return {rounded(v.x()), rounded(v.y()), rounded(v.z())};
}

std::string base64(const std::vector<float>& values) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  const std::size_t n = values.size() * sizeof(float);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned v =
        (bytes[i] << 16) | ((i + 1 < n ? bytes[i + 1] : 0) << 8) | (i + 2 < n ? bytes[i + 2] : 0);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < n ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < n ? kDigits[v & 63] : '=';
  }
  return out;
}

// A stick figure of a link whose geometry is missing: a capsule to each child joint, or for an
// end link one to twice its centre of mass (where a uniform bar of that mass would end).
void addCapsules(json& parts, const LinkVisual& link) {
  std::vector<Eigen::Vector3d> ends;
  for (const auto& c : link.childOrigins)
    if (c.norm() > 1e-3) ends.push_back(c);
  if (ends.empty() && link.centerOfMass.norm() > 1e-3) ends.push_back(2.0 * link.centerOfMass);
  static const double kPalette[][3] = {
      {0.30, 0.45, 0.70}, {0.85, 0.55, 0.20}, {0.35, 0.65, 0.40}, {0.75, 0.35, 0.35}};
  const auto& rgb = kPalette[(link.body + 1) % 4];
  for (const auto& end : ends) {
    const double radius = std::clamp(0.12 * end.norm(), 0.01, 0.05);
    parts.push_back({{"body", link.body},
                     {"type", "capsule"},
                     {"from", vec3(link.bodyFromLink.translation())},
                     {"to", vec3(link.bodyFromLink * end)},
                     {"radius", rounded(radius)},
                     {"color", {rgb[0], rgb[1], rgb[2], 1.0}}});
  }
}

struct Scene {
  json parts = json::array();
  json meshes = json::array();
};

Scene sceneOf(const AnimationInput& in, Log& log) {
  Scene scene;
  const std::string urdfDir = std::filesystem::path(in.urdf).parent_path().string();
  std::map<std::string, int> meshIndex;  // resolved file -> entry of scene.meshes
  for (const LinkVisual& link : multibody::loadUrdfVisuals(in.urdf, in.model)) {
    bool missing = link.shapes.empty();
    for (const auto& shape : link.shapes) {
      static const char* kTypes[] = {"box", "cylinder", "sphere", "mesh"};
      json part = {{"body", link.body},
                   {"type", kTypes[static_cast<int>(shape.type)]},
                   {"size", vec3(shape.size)},
                   {"pose", poseJson(link.bodyFromLink * shape.pose)},
                   {"color", {shape.rgba[0], shape.rgba[1], shape.rgba[2], shape.rgba[3]}}};
      if (shape.type == ShapeType::Mesh) {
        const std::string file = resolveMeshFile(shape.mesh, urdfDir, in.packageRoots);
        auto found = meshIndex.find(file);
        if (!file.empty() && found == meshIndex.end()) {
          try {
            scene.meshes.push_back(base64(readStl(file)));
            found = meshIndex.emplace(file, static_cast<int>(scene.meshes.size()) - 1).first;
          } catch (const InputError& e) {
            log.warn(std::string(e.what()) + "; link '" + link.link + "' drawn as capsules");
          }
        }
        if (found == meshIndex.end()) {
          if (file.empty())
            log.info(in.urdf + ": mesh " + shape.mesh + " of link '" + link.link +
                     "' not found (see PEMO_PACKAGE_PATH); drawn as capsules");
          missing = true;
          continue;
        }
        part["mesh"] = found->second;
      }
      scene.parts.push_back(std::move(part));
    }
    if (missing) addCapsules(scene.parts, link);
  }
  return scene;
}

std::string htmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// The template with its markers, which appear in this order, replaced by the values; the
// values themselves are never searched, so a script may contain anything.
std::string filled(const std::string& page,
                   const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  std::size_t from = 0;
  for (const auto& [marker, value] : values) {
    const auto at = page.find(marker, from);
    if (at == std::string::npos)
      throw Error(ErrorCategory::Internal, "animation template lacks " + marker);
    out.append(page, from, at - from);
    out += value;
    from = at + marker.size();
  }
  return out.append(page, from, std::string::npos);
}

}  // namespace

std::string animationPage(const AnimationInput& in, Log& log) {
  const multibody::Model& model = in.model;
  const double tf = in.trajectory.finalTime();
  // Clamped as a double: a summary may hold any t_f, and an int cast of 1e300 is undefined.
  const int frames = static_cast<int>(
      std::clamp(std::ceil(tf * kAnimationFrameRate) + 1.0, 2.0, double{kMaxAnimationFrames}));
  const auto samples = tasks::sampleSolution(model, in.trajectory, frames);
  multibody::Data data(model);
  json poses = json::array();
  json torque = json::array();
  for (int m = 0; m < frames; ++m) {
    multibody::computeForwardKinematics(model, data, samples.q.col(m));
    for (int j = 0; j < model.nq(); ++j) {
      appendPose(poses, data.framePose[static_cast<std::size_t>(j)]);
      const double limit = in.effort[j];
      torque.push_back(std::isfinite(limit) && limit > 0.0
                           ? std::round(samples.tau(j, m) / limit * 1e4) / 1e4
                           : 0.0);
    }
  }
  Scene scene = sceneOf(in, log);
  const json page = {{"title", in.title},    {"joints", model.jointNames()},
                     {"final_time", tf},     {"frames", frames},
                     {"poses", poses},       {"torque", torque},
                     {"parts", scene.parts}, {"meshes", scene.meshes}};
  std::string dataText = page.dump(-1, ' ', false, json::error_handler_t::replace);
  // "</" would end the <script> element that holds the data; "<\/" is the same JSON string.
  for (auto at = dataText.find("</"); at != std::string::npos; at = dataText.find("</", at + 3))
    dataText.replace(at, 2, "<\\/");

  return filled(assets::kAnimationHtml, {{"@PEMO_TITLE@", htmlEscaped(in.title)},
                                         {"@PEMO_THREE_JS@", assets::kThreeJs},
                                         {"@PEMO_ORBIT_CONTROLS_JS@", assets::kOrbitControlsJs},
                                         {"@PEMO_DATA@", dataText},
                                         {"@PEMO_VIEWER_JS@", assets::kAnimationViewerJs}});
}

}  // namespace pemo::app
