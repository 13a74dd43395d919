// libsdformat as a reference: load one SDF file, print its errors, then the resolved pose of
// every model, link, joint and frame. Used by tests/sdf/test_libsdformat_oracle.py.
//
//   sdformat_oracle FILE [MODEL_DIR ...]
//
// Output, one record per line:
//   error <message>
//   pose <kind> <scope> x y z qw qx qy qz
// A pose is in the top-level frame of its file: the world frame for a world's contents, the
// model frame for a model file. <scope> names the element as `WORLD/model::nested::link` in a
// world named WORLD (a world frame: `WORLD/frame`), as `/model::nested::link` in a model file.
// An <include><uri> is looked up as Gazebo does: `model://NAME` in each MODEL_DIR; a bare or
// relative `NAME` next to FILE, then in each MODEL_DIR (the find callback below; libsdformat 12
// itself looks such a name up only in the current directory, so run this from an empty one).
// Includes inside included models are also looked up next to FILE, not next to their own file.
// libsdformat's own console messages (warnings, renames, some errors) go to stderr.
// Exit status: 0 accepted, 1 rejected (errors printed), 2 usage.
// Build: g++ -O1 -o sdformat_oracle sdformat_oracle.cc $(pkg-config --cflags --libs sdformat12)
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <ignition/math/Pose3.hh>
#include <sdf/sdf.hh>

using Pose = ignition::math::Pose3d;

static void PrintPose(const std::string &kind, const std::string &scope, const Pose &p) {
  std::printf("pose %s %s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", kind.c_str(),
              scope.c_str(), p.Pos().X(), p.Pos().Y(), p.Pos().Z(), p.Rot().W(), p.Rot().X(),
              p.Rot().Y(), p.Rot().Z());
}

static bool g_failed = false;  // any error printed, so the exit status says "rejected"

static void PrintErrors(const sdf::Errors &errors) {
  if (!errors.empty()) g_failed = true;
  for (const auto &e : errors) {
    std::string text = e.Message();
    for (auto &c : text) {
      if (c == '\n') c = ' ';
    }
    std::printf("error %s\n", text.c_str());
  }
}

// The pose of `element` in the frame `to` of the graph it lives in ("world", or "__model__": the
// model holding it). Named explicitly: the default differs by kind (a joint's is its child).
template <typename T>
static bool Resolve(const T *element, const std::string &to, Pose &out) {
  sdf::Errors errors = element->SemanticPose().Resolve(out, to);
  PrintErrors(errors);
  return errors.empty();
}

// `model` and everything in it, given x_tm: the pose of `model` in the top frame.
static void PrintModel(const sdf::Model *model, const Pose &x_tm, const std::string &name) {
  PrintPose("model", name, x_tm);
  Pose p;
  for (uint64_t i = 0; i < model->LinkCount(); ++i) {
    const auto *link = model->LinkByIndex(i);
    if (Resolve(link, "__model__", p)) PrintPose("link", name + "::" + link->Name(), x_tm * p);
  }
  for (uint64_t i = 0; i < model->JointCount(); ++i) {
    const auto *joint = model->JointByIndex(i);
    if (Resolve(joint, "__model__", p)) PrintPose("joint", name + "::" + joint->Name(), x_tm * p);
  }
  for (uint64_t i = 0; i < model->FrameCount(); ++i) {
    const auto *frame = model->FrameByIndex(i);
    if (Resolve(frame, "__model__", p)) PrintPose("frame", name + "::" + frame->Name(), x_tm * p);
  }
  for (uint64_t i = 0; i < model->ModelCount(); ++i) {
    const auto *nested = model->ModelByIndex(i);  // its pose graph is `model`'s
    if (Resolve(nested, "__model__", p)) PrintModel(nested, x_tm * p, name + "::" + nested->Name());
  }
}

int main(int argc, char **argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE [MODEL_DIR ...]\n", argv[0]);
    return 2;
  }
  sdf::ParserConfig config;
  const std::vector<std::string> model_dirs(argv + 2, argv + argc);
  for (const auto &dir : model_dirs) config.AddURIPath("model://", dir);
  const std::string file = argv[1];
  const auto slash = file.find_last_of('/');
  const std::string file_dir = slash == std::string::npos ? "." : file.substr(0, slash);
  // Called by libsdformat for a URI it could not find itself; "" means "not found".
  config.SetFindCallback([model_dirs, file_dir](const std::string &uri) -> std::string {
    const std::string scheme = "model://";
    std::vector<std::string> dirs = model_dirs;
    std::string name = uri;
    if (name.compare(0, scheme.size(), scheme) == 0) {
      name = name.substr(scheme.size());
    } else {
      dirs.insert(dirs.begin(), file_dir);
    }
    for (const auto &dir : dirs) {
      const std::string path = sdf::filesystem::append(dir, name);
      if (sdf::filesystem::exists(path)) return path;
    }
    return "";
  });
  sdf::Root root;
  sdf::Errors errors = root.Load(argv[1], config);
  PrintErrors(errors);
  if (!errors.empty()) return 1;
  for (uint64_t w = 0; w < root.WorldCount(); ++w) {
    const auto *world = root.WorldByIndex(w);
    const std::string scope = world->Name() + "/";
    Pose p;
    for (uint64_t i = 0; i < world->FrameCount(); ++i) {
      const auto *frame = world->FrameByIndex(i);
      if (Resolve(frame, "world", p)) PrintPose("frame", scope + frame->Name(), p);
    }
    for (uint64_t i = 0; i < world->ModelCount(); ++i) {
      const auto *model = world->ModelByIndex(i);
      if (Resolve(model, "world", p)) PrintModel(model, p, scope + model->Name());
    }
  }
  // A model file: poses in the model frame, so the model's own pose is the identity.
  if (root.Model() != nullptr) PrintModel(root.Model(), Pose::Zero, "/" + root.Model()->Name());
  return g_failed ? 1 : 0;
}
