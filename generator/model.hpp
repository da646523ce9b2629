// Model file (models/*.yaml) as plain data. The generator knows nothing about
// any robot: everything it derives comes from one of these.
#pragma once

#include <map>
#include <stdexcept>
#include <limits>
#include <string>
#include <vector>

namespace hybridyn::gen {

// Where a value came from, for error messages: file, 1-based line and column,
// and the key path inside the document ("bodies[3].mass").
struct Location {
  std::string file;
  int line = -1;
  int column = -1;
  std::string path;
  std::string str() const;
};

// A user error in a model file. what() names the file, line, key path, what was
// expected and what came.
class ModelError : public std::runtime_error {
 public:
  ModelError(const Location& where, const std::string& message);
  const Location& where() const { return where_; }

 private:
  Location where_;
};

// An expression as written in the file (parsed later by GiNaC).
struct Expr {
  std::string text;
  Location where;
};

struct Parameter {
  std::string name;
  double value = 0;
  // The values the parameter may take (range: "(0, inf)", "[0, 1.5]"):
  // checked on the model file's value and on every value set at run time.
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  bool lower_open = true, upper_open = true;
  std::string range;  // as written; empty when not given
  std::string unit;
  std::string source;      // where the number comes from (paper section, spec)
  std::string assumption;  // non-empty when the value is this project's assumption
  Location where;
};

struct Coordinate {
  std::string name;
  std::string unit;
  double reference = 0;  // a pose near the constraint manifold, for the mobility check
  bool actuated = false;
  std::string effort;       // name of the actuator effort on this coordinate
  std::string effort_unit;
  // The model file's limits (a URDF joint's <limit>): position bounds in the
  // coordinate's unit, the largest speed and effort; infinite where none is given.
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  double velocity_limit = std::numeric_limits<double>::infinity(), effort_limit = std::numeric_limits<double>::infinity();
  Location where;
};

// One elementary transform of a frame relative to its parent.
struct Transform {
  enum class Kind { RotX, RotY, RotZ, TransX, TransY, TransZ };
  Kind kind;
  Expr amount;
};

struct Frame {
  std::string name;
  std::string parent;  // "world" is the fixed frame 0
  // Applied left to right: T(parent -> frame) = ops[0] * ops[1] * ...
  // A modified DH row (Craig) becomes RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
  std::vector<Transform> ops;
  bool from_dh = false;
  Expr dh_alpha, dh_a, dh_theta, dh_d;  // the row as written, when from_dh
  Location where;
};

struct Point {
  std::string name;
  std::string frame;
  Expr at[3];  // coordinates in `frame`
  Location where;
};

// A direction: from one point to another, or an axis of a frame.
struct Direction {
  bool is_axis = false;
  std::string from, to;  // points, when !is_axis
  std::string frame;     // when is_axis
  int axis = 0;          // 0 x, 1 y, 2 z
  int sign = 1;
};

// A quantity that is not a coordinate but a function of them (a passive joint
// angle). Kind "angle": the rotation about z of `frame` that carries the
// frame's `axis` (in its xy plane) onto the projection of `toward`.
struct Derived {
  std::string name;
  std::string unit;
  std::string frame;
  int axis = 0;   // 0 x, 1 y
  int sign = 1;   // -1 for -x, -y
  Direction toward;
  std::string note;
  Location where;
};

struct Body {
  enum class Kind { Rigid, Rod };
  std::string name;
  Kind kind = Kind::Rigid;
  Expr mass;
  // Rigid: rigid with `frame`; centre of mass and inertia about it in that frame.
  std::string frame;
  Expr com[3];
  Expr inertia[3][3];
  // Rod: a slender body from point `from` to point `to` whose orientation
  // follows them; centre of mass `com_from_start` along it, inertia
  // `inertia_perpendicular` about every axis perpendicular to it, none along it.
  std::string from, to;
  Expr length, com_from_start, inertia_perpendicular;
  std::string assumption;
  Location where;
};

struct Constraint {
  enum class Kind { Distance, PointOnPlane, Coincident, SameOrientation, Expression };
  std::string name;
  Kind kind = Kind::Distance;
  std::string a, b;     // points (Distance, Coincident), point and frame (PointOnPlane), frames (SameOrientation)
  Expr value;           // Distance: the length; Expression: the expression
  int normal = 2;       // PointOnPlane: axis of `b` normal to the plane through its origin
  std::vector<int> components;  // Coincident, SameOrientation: world components used (0 x, 1 y, 2 z)
  std::string paper;    // where the constraint is in the source, for traceability
  Location where;
  int count() const {
    if (kind == Kind::Coincident || kind == Kind::SameOrientation) return static_cast<int>(components.size());
    return 1;
  }
};

// Viscous friction on the rate of a coordinate or derived angle: a term
// 1/2 c rate^2 of the Rayleigh dissipation function (paper eqs. 55, 57).
struct Friction {
  std::string rate_of;
  Expr coefficient;
  Location where;
};

// A force element (the forces: section). Its values are expressions of the
// parameters, the coordinates, their rates (<coordinate>_dot) and the time t;
// a spring's stiffness, rest length and damping of the parameters only.
struct ForceElement {
  enum class Kind { Spring, Generalized, PointForce, BodyTorque };
  std::string name;
  Kind kind = Kind::Spring;
  std::string a, b;  // Spring: the points; PointForce: a is the point; BodyTorque: a is the frame
  Expr stiffness, rest_length, damping;  // Spring (damping "0" when not given)
  bool has_damping = false;
  std::string coordinate;  // Generalized
  Expr value[3];           // Generalized: value[0]; PointForce, BodyTorque: the vector
  std::string in = "world";  // PointForce, BodyTorque: the frame the vector is expressed in
  Location where;
};

struct JointCount {
  std::string type;
  int count = 0;
  int dof = 0;
};

// Grübler–Kutzbach data (paper eq. 1): DOF = space (links - joints - 1) + sum f_i.
struct Mobility {
  int space = 6;
  int links = 0;  // including the fixed base
  std::vector<JointCount> joints;
  Location where;
  int joint_count() const;
  int joint_freedoms() const;
  int gruebler() const { return space * (links - joint_count() - 1) + joint_freedoms(); }
};

struct Model {
  std::string name;   // identifier-like; the generated namespace is hybridyn_<name>
  std::string title;
  std::string file;   // path as given
  std::string file_basename;
  std::string sha256;  // of the file's bytes
  std::vector<Parameter> parameters;
  std::vector<Coordinate> coordinates;
  Expr gravity[3];
  std::vector<Frame> frames;
  std::vector<Point> points;
  std::vector<Derived> derived;
  std::vector<Body> bodies;
  std::vector<Constraint> constraints;
  Mobility mobility;
  // Frames whose world Jacobian (angular, then linear velocity of the origin)
  // and acceleration bias the runtime needs (a tool, the platform).
  std::vector<std::string> jacobian_frames;
  std::string tool_frame;  // outputs.tool: the frame inverse kinematics and tool twists refer to ("" = none)
  std::vector<Friction> friction;
  std::vector<ForceElement> forces;
  // Imported from a URDF (urdf.hpp): there is no mobility section, the
  // mobility is nq - rank J, and redundant closure equations are expected:
  // the generator keeps an independent subset of them at the assembled pose.
  bool imported = false;
  std::vector<std::string> inputs;  // the files read besides the model file (URDF, closures)

  int constraint_count() const;
  const Frame* find_frame(const std::string& n) const;
  const Point* find_point(const std::string& n) const;
};

// Reads and validates a model file. Throws ModelError naming the problem.
Model load_model(const std::string& path);
// One name per constraint equation, in the order of Gamma: a coincident or
// same_orientation constraint's components as name_x, name_y, name_z, any
// other constraint by its name.
std::vector<std::string> constraint_equation_names(const Model& m);
// Same, from text (for tests and fuzzing); `name` is used in messages.
Model parse_model(const std::string& text, const std::string& name);
// The same for the native translation of a URDF (urdf.cpp): no mobility section.
Model parse_imported_model(const std::string& text, const std::string& name);

}  // namespace hybridyn::gen
