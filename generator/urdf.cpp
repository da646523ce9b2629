#include "urdf.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#ifdef HYBRIDYN_HAVE_URDF
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#endif

namespace hybridyn::gen {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& msg) {
  throw ModelError(Location{file, -1, -1, ""}, msg);
}

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the " + what + " for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The shortest decimal that reads back as v.
std::string num(double v) {
  if (v == 0) return "0";
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  for (int digits = 1;; ++digits) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    if (digits >= 17 || std::stod(os.str()) == v) return os.str();
  }
}

YAML::Node flow(YAML::Node n) {
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node load_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ModelError(Location{file, e.mark.line >= 0 ? e.mark.line + 1 : -1, e.mark.column >= 0 ? e.mark.column + 1 : -1, ""},
                     "YAML syntax error: " + e.msg);
  }
}

}  // namespace

#ifdef HYBRIDYN_HAVE_URDF

namespace {

// urdfdom reports through console_bridge; collect its messages for ours.
class Collect : public console_bridge::OutputHandler {
 public:
  std::string text;
  void log(const std::string& t, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text += (text.empty() ? "" : "; ") + t;
  }
};

// URDF names may hold '-', '.', '/': the native format's names may not.
std::string sanitize(const std::string& s) {
  std::string r;
  for (char ch : s) r += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (r.empty() || std::isdigit(static_cast<unsigned char>(r[0]))) r = "_" + r;
  return r;
}

struct Rpy {
  double roll, pitch, yaw;
};

// Roll, pitch and yaw with R = Rz(yaw) Ry(pitch) Rx(roll) for urdfdom's
// rotation (the file's rpy, kept as a quaternion). Not urdfdom's getRPY: it
// rounds every pitch within 4.5e-3 rad of +-pi/2 to +-pi/2 (an origin with
// rpy = "0.3 1.567 0.2" came out as rot_z(-0.101) rot_y(pi/2), 3.8e-3 rad
// off). Here pitch = atan2(-r20, hypot(r00, r10)) and yaw = atan2(r10, r00)
// from the matrix, and roll from what is left, Ry(-pitch) Rz(-yaw) R =
// Rx(roll), so that the three reproduce R to rounding also at gimbal lock
// (hypot = 0: yaw = 0, roll takes the rest); away from it (cos pitch > 1/2)
// roll = atan2(r21, r22) directly.
Rpy rpy_of(const urdf::Rotation& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  const double r00 = 1 - 2 * (y * y + z * z), r10 = 2 * (x * y + w * z), r20 = 2 * (x * z - w * y);
  const double r01 = 2 * (x * y - w * z), r11 = 1 - 2 * (x * x + z * z), r21 = 2 * (y * z + w * x);
  const double r22 = 1 - 2 * (x * x + y * y);
  Rpy r;
  const double cos_pitch = std::hypot(r00, r10);
  r.yaw = std::atan2(r10, r00);
  r.pitch = std::atan2(-r20, cos_pitch);
  if (cos_pitch > 0.5) {
    r.roll = std::atan2(r21, r22);  // away from gimbal lock: directly (a roll of 0 stays 0)
  } else {
    // Column 1 of Ry(-pitch) Rz(-yaw) R = Rx(roll) is (0, cos roll, sin roll).
    const double cy = std::cos(r.yaw), sy = std::sin(r.yaw), cp = std::cos(r.pitch), sp = std::sin(r.pitch);
    const double cos_roll = -sy * r01 + cy * r11;                  // row 1 of Rz(-yaw) R
    const double sin_roll = sp * (cy * r01 + sy * r11) + cp * r21;  // sp row 0 + cp row 2 of it
    r.roll = std::atan2(sin_roll, cos_roll);
  }
  // An angle at rounding level is 0 (no transform written, the generated
  // code keeps its structural zeros): a file's rpy of 0 came back as 3e-17.
  for (double* a : {&r.roll, &r.pitch, &r.yaw})
    if (std::fabs(*a) <= 8 * std::numeric_limits<double>::epsilon() / 2) *a = 0;
  return r;
}

// Elementary transforms of a URDF origin: translation, then R = Rz(yaw) Ry(pitch) Rx(roll).
void origin_ops(const urdf::Pose& o, YAML::Node& ops) {
  const double t[3] = {o.position.x, o.position.y, o.position.z};
  const char* tn[3] = {"trans_x", "trans_y", "trans_z"};
  for (int i = 0; i < 3; ++i)
    if (t[i] != 0) {
      YAML::Node n;
      n[tn[i]] = num(t[i]);
      ops.push_back(flow(n));
    }
  const Rpy r = rpy_of(o.rotation);
  const std::pair<const char*, double> rot[3] = {{"rot_z", r.yaw}, {"rot_y", r.pitch}, {"rot_x", r.roll}};
  for (const auto& [k, v] : rot)
    if (v != 0) {
      YAML::Node n;
      n[k] = num(v);
      ops.push_back(flow(n));
    }
}

void op(YAML::Node& ops, const char* kind, const std::string& amount) {
  YAML::Node n;
  n[kind] = amount;
  ops.push_back(flow(n));
}

// The joint's motion about (revolute) or along (prismatic) its unit axis a: an
// elementary transform when a is a coordinate axis, else Rz(phi) Ry(theta)
// carrying z onto a, the motion along z, and the inverse rotation.
void motion_ops(const urdf::Joint& j, const std::string& q, bool rotation, YAML::Node& ops, const std::string& file) {
  Eigen::Vector3d a(j.axis.x, j.axis.y, j.axis.z);
  if (!(a.norm() > 0) || !a.allFinite()) fail(file, "joint '" + j.name + "': the axis is zero");
  a.normalize();
  const char* rk[3] = {"rot_x", "rot_y", "rot_z"};
  const char* tk[3] = {"trans_x", "trans_y", "trans_z"};
  for (int i = 0; i < 3; ++i)
    if (std::fabs(std::fabs(a[i]) - 1) < 1e-15) {
      op(ops, rotation ? rk[i] : tk[i], a[i] > 0 ? q : "-" + q);
      return;
    }
  const double theta = std::acos(std::max(-1.0, std::min(1.0, a.z()))), phi = std::atan2(a.y(), a.x());
  if (phi != 0) op(ops, "rot_z", num(phi));
  op(ops, "rot_y", num(theta));
  op(ops, rotation ? "rot_z" : "trans_z", q);
  op(ops, "rot_y", num(-theta));
  if (phi != 0) op(ops, "rot_z", num(-phi));
}

std::vector<std::string> joint_order(const std::string& text) {
  std::vector<std::string> names;
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return names;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    if (const char* n = j->Attribute("name")) names.push_back(n);
  return names;
}

}  // namespace

bool urdf_supported() { return true; }

std::string translate_urdf(const UrdfImport& in) {
  const std::string& file = in.urdf;
  const std::string text = read_text(file, "URDF file");
  Collect collect;
  console_bridge::useOutputHandler(&collect);
  urdf::ModelInterfaceSharedPtr robot = urdf::parseURDF(text);
  console_bridge::restorePreviousOutputHandler();
  if (!robot) fail(file, "not a valid URDF (urdfdom: " + (collect.text.empty() ? "no message" : collect.text) + ")");

  // Names: the root link is the world; links are frames, movable joints coordinates.
  const std::string root = robot->getRoot()->name;
  std::map<std::string, std::string> frame_of;  // URDF link name -> native frame name
  std::map<std::string, std::string> owner;     // native name -> what took it, for clashes
  auto take = [&](const std::string& native, const std::string& what) {
    auto [it, fresh] = owner.emplace(native, what);
    if (!fresh) fail(file, what + " and " + it->second + " both become the name '" + native + "' in the native model; rename one");
  };
  for (const char* reserved : {"world", "pi", "Pi", "Euler", "Catalan", "I", "g", "t"}) owner[reserved] = std::string("a reserved name");
  owner.erase("world");
  frame_of[root] = "world";
  take("world", "the root link '" + root + "'");
  std::vector<urdf::LinkSharedPtr> links;
  robot->getLinks(links);
  for (const auto& l : links)
    if (l->name != root) {
      frame_of[l->name] = sanitize(l->name);
      take(frame_of[l->name], "link '" + l->name + "'");
    }

  std::vector<std::string> order = joint_order(text);
  std::vector<urdf::JointConstSharedPtr> movable;
  std::map<std::string, std::string> coordinate_of;
  for (const std::string& n : order) {
    urdf::JointConstSharedPtr j = robot->getJoint(n);
    if (!j) continue;
    if (j->mimic) fail(file, "joint '" + n + "' is a mimic joint (of '" + j->mimic->joint_name + "'): not supported; write the coupling as a closure or an expression constraint in a native model");
    if (j->type == urdf::Joint::FLOATING || j->type == urdf::Joint::PLANAR)
      fail(file, "joint '" + n + "' is " + (j->type == urdf::Joint::FLOATING ? "floating" : "planar") +
                     ": not supported (write it as revolute and prismatic joints through massless links)");
    if (j->type == urdf::Joint::UNKNOWN) fail(file, "joint '" + n + "' has an unknown type");
    if (j->type == urdf::Joint::FIXED) continue;
    coordinate_of[n] = sanitize(n);
    take(coordinate_of[n], "joint '" + n + "'");
    movable.push_back(j);
  }

  YAML::Node m;
  m["format"] = "hybridyn-model 1";
  std::string name = in.name.empty() ? sanitize(robot->getName()) : in.name;
  m["name"] = name;
  m["title"] = "URDF robot '" + robot->getName() + "'";
  m["source"] = "imported from " + fs::path(file).filename().string() +
                (in.closures.empty() ? "" : " with closures " + fs::path(in.closures).filename().string());
  YAML::Node g;
  g["value"] = "9.81";
  g["unit"] = "m/s^2";
  g["source"] = "standard gravity (the URDF import's default, along -z)";
  m["parameters"]["g"] = g;
  YAML::Node grav;
  grav.push_back("0");
  grav.push_back("0");
  grav.push_back("-g");
  m["gravity"] = flow(grav);

  // Reference values (a model file's urdf.reference), zero otherwise.
  std::map<std::string, std::string> reference;
  YAML::Node over;
  if (!in.overrides.empty()) over = load_yaml(in.overrides, in.overrides_file);
  if (over && over["urdf"] && over["urdf"]["reference"]) {
    const YAML::Node r = over["urdf"]["reference"];
    if (!r.IsMap()) fail(in.overrides_file, "urdf.reference: expected a mapping of joint names to values");
    for (const auto& kv : r) {
      const std::string jn = kv.first.Scalar();
      if (!coordinate_of.count(jn))
        fail(in.overrides_file, "urdf.reference: '" + jn + "' is not a movable joint of " + file);
      reference[jn] = kv.second.Scalar();
    }
  }

  // Closures.
  std::set<std::string> motors;
  std::vector<std::pair<std::string, std::string>> loops;
  std::vector<bool> full;
  if (!in.closures.empty()) {
    const std::string& cf = in.closures;
    YAML::Node c = load_yaml(read_text(cf, "closure file"), cf);
    if (c.IsNull()) c = YAML::Node(YAML::NodeType::Map);  // an empty file: an open tree without motors
    if (!c.IsMap()) fail(cf, "expected a mapping with closed_loop, type and name_mot (an open tree: name_mot alone)");
    for (const auto& kv : c) {
      const std::string k = kv.first.Scalar();
      if (k != "closed_loop" && k != "type" && k != "name_mot")
        fail(cf, "unknown key '" + k + "' (expected closed_loop, type, name_mot)");
    }
    auto frame = [&](const std::string& f, std::size_t i) {
      // A link's frame, or a joint's: the frame of its child link, after its motion.
      if (frame_of.count(f)) return frame_of[f];
      if (urdf::JointConstSharedPtr j = robot->getJoint(f)) return frame_of[j->child_link_name];
      fail(cf, "closed_loop[" + std::to_string(i) + "]: unknown frame '" + f + "' (neither a link nor a joint of " + file + ")");
    };
    const YAML::Node cl = c["closed_loop"], ty = c["type"];
    if (cl && !cl.IsSequence()) fail(cf, "closed_loop: expected a list of frame pairs [[frame_A, frame_B], ...]");
    if (cl) {
      if (!ty || !ty.IsSequence() || ty.size() != cl.size())
        fail(cf, "type: expected a list of '3d' or '6d', one per closed_loop pair (" + std::to_string(cl.size()) + ")");
      for (std::size_t i = 0; i < cl.size(); ++i) {
        if (!cl[i].IsSequence() || cl[i].size() != 2 || !cl[i][0].IsScalar() || !cl[i][1].IsScalar())
          fail(cf, "closed_loop[" + std::to_string(i) + "]: expected two frame names [frame_A, frame_B]");
        loops.push_back({frame(cl[i][0].Scalar(), i), frame(cl[i][1].Scalar(), i)});
        const std::string t = ty[i].IsScalar() ? ty[i].Scalar() : "";
        if (t != "3d" && t != "6d" && t != "3D" && t != "6D")
          fail(cf, "type[" + std::to_string(i) + "]: expected '3d' or '6d', got '" + t + "'");
        full.push_back(t == "6d" || t == "6D");
        if (loops.back().first == loops.back().second)
          fail(cf, "closed_loop[" + std::to_string(i) + "]: both frames are '" + loops.back().first + "'");
      }
    }
    if (const YAML::Node nm = c["name_mot"]) {
      if (!nm.IsSequence()) fail(cf, "name_mot: expected a list of joint names");
      for (std::size_t i = 0; i < nm.size(); ++i) {
        const std::string jn = nm[i].IsScalar() ? nm[i].Scalar() : "";
        if (!coordinate_of.count(jn)) {
          urdf::JointConstSharedPtr j = robot->getJoint(jn);
          fail(cf, "name_mot[" + std::to_string(i) + "]: '" + jn + "' is " +
                       (j ? "a fixed joint, not a movable one" : "not a joint of " + file));
        }
        motors.insert(jn);
      }
    }
  }

  YAML::Node coords(YAML::NodeType::Sequence);
  for (const auto& j : movable) {
    YAML::Node q;
    q["name"] = coordinate_of[j->name];
    const bool prismatic = j->type == urdf::Joint::PRISMATIC;
    q["unit"] = prismatic ? "m" : "rad";
    q["reference"] = reference.count(j->name) ? reference[j->name] : "0";
    if (motors.count(j->name)) {
      YAML::Node a;
      a["effort"] = (prismatic ? "f_" : "tau_") + coordinate_of[j->name];
      a["unit"] = prismatic ? "N" : "N*m";
      q["actuated"] = flow(a);
    }
    if (j->limits) {
      // As the URDF writes them; a continuous joint has no position bounds.
      YAML::Node l;
      if (j->type != urdf::Joint::CONTINUOUS) {
        l["lower"] = num(j->limits->lower);
        l["upper"] = num(j->limits->upper);
      }
      l["velocity"] = num(j->limits->velocity);
      l["effort"] = num(j->limits->effort);
      q["limits"] = flow(l);
    }
    q["note"] = std::string("URDF ") + (prismatic ? "prismatic" : j->type == urdf::Joint::CONTINUOUS ? "continuous" : "revolute") +
                " joint '" + j->name + "'";
    coords.push_back(flow(q));
  }
  if (coords.size() == 0) fail(file, "the robot has no revolute, continuous or prismatic joint");
  m["coordinates"] = coords;

  // Frames, parents first: depth-first from the root.
  YAML::Node frames(YAML::NodeType::Sequence), bodies(YAML::NodeType::Sequence);
  std::vector<urdf::LinkConstSharedPtr> stack = {robot->getRoot()};
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr l = stack.back();
    stack.pop_back();
    for (auto it = l->child_links.rbegin(); it != l->child_links.rend(); ++it) stack.push_back(*it);
    if (l->name != root) {
      const urdf::JointConstSharedPtr& j = l->parent_joint;
      YAML::Node f;
      f["name"] = frame_of[l->name];
      f["parent"] = frame_of[j->parent_link_name];
      YAML::Node ops(YAML::NodeType::Sequence);
      origin_ops(j->parent_to_joint_origin_transform, ops);
      if (j->type != urdf::Joint::FIXED)
        motion_ops(*j, coordinate_of[j->name], j->type != urdf::Joint::PRISMATIC, ops, file);
      f["transforms"] = ops;
      f["note"] = "URDF link '" + l->name + "', joint '" + j->name + "'";
      frames.push_back(f);
    }
    // The root is the ground: its inertia does not move.
    if (l->name == root || !l->inertial) continue;
    const urdf::Inertial& I = *l->inertial;
    Eigen::Matrix3d Ic;
    Ic << I.ixx, I.ixy, I.ixz, I.ixy, I.iyy, I.iyz, I.ixz, I.iyz, I.izz;
    if (!(I.mass >= 0) || !std::isfinite(I.mass))
      fail(file, "link '" + l->name + "': expected a mass >= 0, got " + num(I.mass));
    if (!Ic.allFinite()) fail(file, "link '" + l->name + "': the inertia is not finite");
    const Eigen::Vector3d mom = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ic).eigenvalues();
    const double tol = 1e-12 * std::max(1e-300, mom.cwiseAbs().maxCoeff());
    if (mom.minCoeff() < -tol)
      fail(file, "link '" + l->name + "': the inertia tensor is not positive semi-definite (principal moments " +
                     num(mom[0]) + ", " + num(mom[1]) + ", " + num(mom[2]) + ")");
    if (mom[0] + mom[1] < mom[2] - tol)
      fail(file, "link '" + l->name + "': the inertia tensor violates the triangle inequality (principal moments " +
                     num(mom[0]) + " + " + num(mom[1]) + " < " + num(mom[2]) + ")");
    if (I.mass == 0 && Ic.isZero(0)) continue;  // a massless link (a ball joint's intermediate)
    // The inertial frame's axes into the link frame: I_link = R I R^T about the centre of mass.
    double x, y, z, w;
    I.origin.rotation.getQuaternion(x, y, z, w);
    const Eigen::Matrix3d R = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
    const Eigen::Matrix3d Il = R * Ic * R.transpose();
    YAML::Node b;
    b["name"] = frame_of[l->name] + "_body";
    b["frame"] = frame_of[l->name];
    b["mass"] = num(I.mass);
    YAML::Node com;
    com.push_back(num(I.origin.position.x));
    com.push_back(num(I.origin.position.y));
    com.push_back(num(I.origin.position.z));
    b["com"] = flow(com);
    YAML::Node rows;
    for (int r = 0; r < 3; ++r) {
      YAML::Node row;
      // Symmetric by construction: the upper triangle's values on both sides.
      for (int c = 0; c < 3; ++c) row.push_back(num(r <= c ? Il(r, c) : Il(c, r)));
      rows.push_back(flow(row));
    }
    b["inertia"]["matrix"] = flow(rows);
    b["note"] = "URDF link '" + l->name + "' inertial";
    take(frame_of[l->name] + "_body", "the body of link '" + l->name + "'");
    bodies.push_back(b);
  }
  m["frames"] = frames;
  if (bodies.size() == 0) fail(file, "no link has a mass or inertia: there are no dynamics to generate");
  m["bodies"] = bodies;

  YAML::Node points(YAML::NodeType::Sequence), constraints(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const std::string base = "loop_" + loops[i].first + "_" + loops[i].second;
    take(base, "closure " + std::to_string(i));
    for (int s = 0; s < 2; ++s) {
      YAML::Node p;
      p["name"] = base + (s ? "_b" : "_a");
      take(base + (s ? "_b" : "_a"), "a point of closure " + std::to_string(i));
      p["frame"] = s ? loops[i].second : loops[i].first;
      YAML::Node at;
      for (int k = 0; k < 3; ++k) at.push_back("0");
      p["at"] = flow(at);
      points.push_back(flow(p));
    }
    YAML::Node k;
    k["name"] = base;
    k["coincident"]["points"].push_back(base + "_a");
    k["coincident"]["points"].push_back(base + "_b");
    k["coincident"] = flow(k["coincident"]);
    constraints.push_back(flow(k));
    if (full[i]) {
      YAML::Node o;
      o["name"] = base + "_rot";
      take(base + "_rot", "the orientation of closure " + std::to_string(i));
      o["same_orientation"]["frames"].push_back(loops[i].first);
      o["same_orientation"]["frames"].push_back(loops[i].second);
      o["same_orientation"] = flow(o["same_orientation"]);
      constraints.push_back(flow(o));
    }
  }
  if (points.size()) m["points"] = points;
  m["constraints"] = constraints;

  // A model file's own sections add to (parameters) or replace (the rest) the translation's.
  if (over) {
    if (!over.IsMap()) fail(in.overrides_file, "expected a model (a YAML mapping)");
    static const std::set<std::string> allowed = {"format", "name", "title", "source", "urdf", "parameters",
                                                  "gravity", "outputs", "friction", "forces"};
    for (const auto& kv : over) {
      const std::string k = kv.first.Scalar();
      if (!allowed.count(k))
        fail(in.overrides_file, "'" + k + "': a model file with a urdf section may give only format, name, title, "
                                "source, parameters, gravity, outputs, friction and forces (the rest comes from the URDF)");
      if (k == "format" || k == "urdf" || k == "name") continue;
      if (k == "parameters") {
        if (!kv.second.IsMap()) fail(in.overrides_file, "parameters: expected a mapping of parameter names");
        for (const auto& p : kv.second) m["parameters"][p.first.Scalar()] = p.second;
      } else {
        m[k] = kv.second;
      }
    }
  }
  YAML::Emitter out;
  out.SetIndent(2);
  out << m;
  return std::string(out.c_str()) + "\n";
}

#else

bool urdf_supported() { return false; }
std::string translate_urdf(const UrdfImport& in) {
  fail(in.urdf, "this hybridyn-gen was built without URDF import (install liburdfdom-dev and rebuild)");
}

#endif

Model import_urdf(const UrdfImport& in) {
  const std::string text = translate_urdf(in);
  // Messages about the translation name the lines of --print-model's text.
  const std::string origin = in.overrides_file.empty() ? in.urdf : in.overrides_file;
  Model m = parse_imported_model(text, origin + " (native translation; see hybridyn-gen --print-model)");
  m.file = origin;
  m.mobility.where = Location{origin, -1, -1, ""};  // assembly and rank refusals name the file given
  m.file_basename = fs::path(origin).filename().string();
  m.inputs = {in.urdf};
  if (!in.closures.empty()) m.inputs.push_back(in.closures);
  return m;
}

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The import a path stands for, or false for a native model file.
bool as_import(const std::string& path, const std::string& closures, UrdfImport& in) {
  if (ends_with(path, ".urdf") || ends_with(path, ".URDF")) {
    in.urdf = path;
    in.closures = closures;
    return true;
  }
  if (!closures.empty()) fail(path, "--closures goes with a URDF file (ROBOT.urdf), not with a model file");
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;  // load_model's message
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  if (text.find("urdf") == std::string::npos) return false;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return false;  // load_model's message, with line and column
  }
  if (!root.IsMap() || !root["urdf"]) return false;
  const YAML::Node u = root["urdf"];
  if (!u.IsMap() || !u["file"] || !u["file"].IsScalar())
    fail(path, "urdf: expected {file: ROBOT.urdf, closures: CLOSURES.yaml, reference: {joint: value}} (closures and reference optional)");
  for (const auto& kv : u) {
    const std::string k = kv.first.Scalar();
    if (k != "file" && k != "closures" && k != "reference")
      fail(path, "urdf: unknown key '" + k + "' (expected file, closures, reference)");
  }
  if (!root["format"] || root["format"].Scalar() != "hybridyn-model 1") fail(path, "format: expected 'hybridyn-model 1'");
  const fs::path dir = fs::path(path).parent_path();
  in.urdf = (dir / u["file"].Scalar()).string();
  if (u["closures"]) in.closures = (dir / u["closures"].Scalar()).string();
  if (root["name"]) in.name = root["name"].Scalar();
  in.overrides = text;
  in.overrides_file = path;
  return true;
}

}  // namespace

Model load_any_model(const std::string& path, const std::string& closures) {
  UrdfImport in;
  if (!as_import(path, closures, in)) return load_model(path);
  return import_urdf(in);
}

std::string native_text(const std::string& path, const std::string& closures) {
  UrdfImport in;
  if (!as_import(path, closures, in)) return read_text(path, "model file");
  return translate_urdf(in);
}

}  // namespace hybridyn::gen
