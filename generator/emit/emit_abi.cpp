// Emit, robot-independent part: the RobotModel struct, the Python method table and stubs, and
// README's ABI block, all printed from the ABI table.
#include "emit_abi.hpp"

#include "abi_table.hpp"
#include "parse.hpp"  // sha256_hex

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>
#include <vector>

namespace dynreg::gen {

namespace {

using abi::Arg;
using abi::Dim;
using abi::Function;

std::string c_escaped(const std::string& s) {
  std::string r;
  for (char c : s) r += c == '\n' ? std::string("\\n") : c == '"' ? std::string("\\\"") : c == '\\' ? std::string("\\\\") : std::string(1, c);
  return r;
}

// "const double* q, double min_abs_det, double* Y": the parameters of a pointer to f.
std::string pointer_parameters(const Function& f) {
  std::string s;
  for (const Arg& a : f.args) {
    s += s.empty() ? "" : ", ";
    s += a.kind == Arg::scalar ? "double " : a.kind == Arg::in ? "const double* " : "double* ";
    s += a.name;
  }
  return s.empty() ? "void" : s;
}

// "q[n]", "Y[n*p]": an argument with its C size.
std::string sized(const Arg& a) {
  if (a.kind == Arg::scalar) return a.name;
  const std::string size = a.cols == Dim::one ? abi::dim_text(a.rows) : fmt::format("{}*{}", abi::dim_text(a.rows), abi::dim_text(a.cols));
  return fmt::format("{}[{}]", a.name, size);
}

// A C comment of `text` at `indent`, wrapped at 100 columns.
std::string comment(const std::string& text, const std::string& indent) {
  std::istringstream words(text);
  std::string w, line = indent + "/*", out;
  while (words >> w) {
    if (line.size() + 1 + w.size() > 97 && line.size() > indent.size() + 3) {
      out += line + "\n";
      line = indent + "  ";
    }
    line += " " + w;
  }
  return out + line + " */\n";
}

// A size as Python states it: the task coordinates are n (m = n wherever the functions exist).
std::string python_dim(Dim d) { return d == Dim::m ? "n" : abi::dim_text(d); }

std::string struct_body() {
  std::string s;
  s += "/* An argument of a generated function: rows x cols doubles, row-major (cols = 1: a vector);\n"
       "   rows = 0: a scalar. `output`: 1 for the array the function writes (the last one). */\n"
       "struct dynreg_abi_argument {\n  const char* name;\n  int rows, cols;\n  int output;\n};\n\n"
       "/* A generated function: its name without the robot prefix, and its arguments at the robot's\n"
       "   sizes. `absent`: null, or why this robot has none (its pointer is then null and it has no\n"
       "   arguments). `returns_status`: 1 if it returns int (0, or 1 with the outputs untouched). */\n"
       "struct dynreg_abi_function {\n  const char* name;\n  const char* absent;\n  int returns_status;\n"
       "  int num_arguments;\n  const struct dynreg_abi_argument* arguments;\n};\n\n";
  s += "/* What a standard parameter theta_k is (0-based indices): of link `index` the inertial\n"
       "   parameter `component` (0..9: m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz; theta_k with\n"
       "   k = 10 index + component), the rotor inertia I_m of joint `index`, or its viscous or\n"
       "   Coulomb friction coefficient or constant torque offset (component 0). */\n"
       "enum dynreg_standard_parameter_kind {\n  DYNREG_THETA_LINK = 0,\n  DYNREG_THETA_ROTOR = 1,\n"
       "  DYNREG_THETA_VISCOUS = 2,\n  DYNREG_THETA_COULOMB = 3,\n  DYNREG_THETA_OFFSET = 4\n};\n"
       "struct dynreg_standard_parameter {\n  int kind;\n  int index;\n  int component;\n};\n\n"
       "/* A nonzero entry of P (pi = P theta): pi[row] has `value` times theta[col]. */\n"
       "struct dynreg_base_map_entry {\n  int row;\n  int col;\n  double value;\n};\n\n";
  s += "/* A generated robot as one table, <robot>_robot_model(): every array is row-major; n = dof,\n"
       "   p = number of base parameters pi, N = number of standard parameters theta, m = n task\n"
       "   coordinates. */\n"
       "struct dynreg_robot_model {\n"
       "  const char* abi; /* DYNREG_ABI_FINGERPRINT of the table it was generated from */\n"
       "  const char* name;\n  int dof;      /* n */\n  int num_base; /* p */\n  int num_std;  /* N */\n"
       "  const char* const* base_parameter_names;     /* p */\n"
       "  const char* const* standard_parameter_names; /* N */\n"
       "  const struct dynreg_standard_parameter* standard_parameter_layout; /* N */\n"
       "  int num_base_map_entries;\n"
       "  const struct dynreg_base_map_entry* base_map; /* the nonzeros of P, row by row: pi = P theta */\n"
       "  int num_functions;\n"
       "  const struct dynreg_abi_function* functions; /* in the order of the pointers below */\n";
  for (const Function& f : abi::abi_table()) {
    std::string ins, outs;
    for (const Arg& a : f.args) {
      std::string& list = a.kind == Arg::out ? outs : ins;
      list += (list.empty() ? "" : ", ") + sized(a);
    }
    s += comment(fmt::format("{}{}: {} -> {}", f.summary,
                             f.availability == abi::Availability::every_robot ? "" : " (null unless n = 3 or 6)", ins, outs),
                 "  ");
    s += fmt::format("  {} (*{})({});\n", f.returns_status() ? "int" : "void", f.name, pointer_parameters(f));
  }
  s += "};\n";
  return s;
}

}  // namespace

std::string robot_model_struct() {
  const std::string body = struct_body();
  return fmt::format("#ifndef DYNREG_ROBOT_MODEL_DEFINED\n#define DYNREG_ROBOT_MODEL_DEFINED\n"
                     "/* The struct of every generated robot, printed from dynreg's ABI table (generator/abi_table/abi_table.cpp). */\n"
                     "#define DYNREG_ABI_FINGERPRINT \"{}\"\n\n{}#endif /* DYNREG_ROBOT_MODEL_DEFINED */\n",
                     sha256_hex(body).substr(0, 16), body);
}

std::string robot_model_header() {
  return std::string("/* Generated by dynreg " DYNREG_VERSION " from its ABI table (generator/abi_table/abi_table.cpp).\n"
         "   DO NOT EDIT: regenerate with `dynreg abi --c-header -o common/abi/dynreg_robot_model.h`.\n\n"
         "   A generated robot seen through one table of function pointers: the runtime's RobotModel\n"
         "   (robot_model.hpp), filled by <robot>_robot_model() of the robot's generated code. Every\n"
         "   generated <robot>.h carries the same definition. */\n") +
         "#ifndef DYNREG_ROBOT_MODEL_H\n#define DYNREG_ROBOT_MODEL_H\n\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n" +
         robot_model_struct() + "\n#ifdef __cplusplus\n}  /* extern \"C\" */\n#endif\n\n#endif\n";
}

std::string python_bindings() {
  std::string s = "// Generated by dynreg " DYNREG_VERSION " from its ABI table (generator/abi_table/abi_table.cpp): one method per\n"
                  "// generated function, included by python/src/robot.cpp's bind_abi. DO NOT EDIT.\n";
  for (const Function& f : abi::abi_table()) {
    std::string sig;
    for (const Arg& a : f.args) {
      if (a.kind == Arg::out) continue;
      sig += (sig.empty() ? "" : ", ") + std::string(a.name) +
             (a.kind == Arg::scalar ? (a.positive ? ">0" : "") : "[" + python_dim(a.rows) + "]");
    }
    std::string outs;
    for (const Arg* o : abi::outputs(f))
      outs += fmt::format("{}{}[{}{}]", outs.empty() ? "" : ", ", o->name, python_dim(o->rows), o->cols == Dim::one ? "" : "," + python_dim(o->cols));
    sig += " -> " + outs;
    s += fmt::format("def_abi<&RobotModel::{0}>(c, \"{0}\", \"{1}\",\n    \"{2}\");\n", f.name, sig, c_escaped(f.python_doc));
  }
  return s;
}

std::string python_stubs(const std::string& stub_template) {
  const std::string marker = "    # @DYNREG_ABI_METHODS@\n";
  const size_t at = stub_template.find(marker);
  if (at == std::string::npos) throw std::invalid_argument("the stub template has no line '" + marker.substr(0, marker.size() - 1) + "'");
  std::string m;
  for (const Function& f : abi::abi_table()) {
    std::string params;
    for (const Arg& a : f.args)
      if (a.kind != Arg::out) params += fmt::format("{}: {}, ", a.name, a.kind == Arg::scalar ? "float" : "_Array");
    const std::vector<const Arg*> outs = abi::outputs(f);
    std::string shape, batched, types;
    for (const Arg* o : outs) {
      const std::string one = o->cols == Dim::one ? "(" + python_dim(o->rows) + ",)" : "(" + python_dim(o->rows) + ", " + python_dim(o->cols) + ")";
      shape += (shape.empty() ? "" : ", ") + one;
      batched += (batched.empty() ? "" : ", ") + (o->cols == Dim::one ? "(B, " + python_dim(o->rows) + ")" : "(B, " + one.substr(1));
      types += types.empty() ? "_Out" : ", _Out";
    }
    const bool several = outs.size() > 1;
    // With a status the outputs and the status are one flat tuple (qdd, dq, dqd, dtau, status).
    if (several && !f.returns_status()) shape = "(" + shape + ")", batched = "(" + batched + ")";
    const std::string status = "Union[int, npt.NDArray[np.int32]]";
    const std::string result = f.returns_status() ? "tuple[" + types + ", " + status + "]" : several ? "tuple[" + types + "]" : "_Out";
    const std::string out_type = several ? "tuple[" + types + "]" : "_Out";
    const std::string shapes = f.returns_status() ? fmt::format("({}, status) or ({}, (B,))", shape, batched) : fmt::format("{}, or {}", shape, batched);
    m += fmt::format("    def {}(self, {}*, out: Optional[{}] = None) -> {}:\n        \"\"\"{}: {}.{}\"\"\"\n", f.name, params, out_type,
                     result, f.summary, shapes,
                     f.availability == abi::Availability::every_robot ? "" : " Only if has_task_functions (n = 3 or 6).");
  }
  return stub_template.substr(0, at) + m + stub_template.substr(at + marker.size());
}

std::string readme_abi_block() {
  std::string every, task;
  std::vector<std::string> macros;  // of the functions not every robot has
  for (const Function& f : abi::abi_table()) {
    if (f.availability != abi::Availability::every_robot) macros.push_back("`<robot>_" + abi::absent_macro(f) + "`");
    std::string& s = f.availability == abi::Availability::every_robot ? every : task;
    const std::string head = fmt::format("{} <robot>_{}(", f.returns_status() ? "int" : "void", f.name);
    std::string line = head;
    std::string text;
    for (size_t k = 0; k < f.args.size(); ++k) {
      const Arg& a = f.args[k];
      const std::string arg = (a.kind == Arg::scalar ? "double " : a.kind == Arg::in ? "const double " : "double ") + sized(a) +
                              (k + 1 < f.args.size() ? "," : ");");
      if (line.size() + arg.size() + 1 > 100 && line.size() > head.size()) {
        text += line + "\n";
        line = std::string(head.size(), ' ');
      } else if (line.size() > head.size()) {
        line += " ";
      }
      line += arg;
    }
    text += line + "\n";
    s += comment(f.summary, "") + text;
  }
  std::string macro_list;
  for (size_t k = 0; k < macros.size(); ++k)
    macro_list += (k == 0 ? "" : k + 1 == macros.size() ? " and " : ", ") + macros[k];
  return "<!-- The C ABI, printed from generator/abi_table/abi_table.cpp by `dynreg abi --readme`; a test compares. -->\n"
         "```c\n" + every +
         "extern const char* const <robot>_base_parameter_names[p];\n"
         "extern const char* const <robot>_standard_parameter_names[N];\n"
         "const struct dynreg_robot_model* <robot>_robot_model(void);  /* all of the above, one table */\n"
         "/* Outside the table: the generated code's own sine and cosine (within 1 ulp of libm, |x| <= 100). */\n"
         "void <robot>_sincos(double x, double* s, double* c);\n```\n\n"
         "The task-space functions, for robots whose task Jacobian is square: n = 3 with the position task\n"
         "(m = 3, x = origin of the last frame) or n = 6 with position and orientation (m = 6, geometric\n"
         "Jacobian; r and ṙ stack linear then angular velocity). Both return 0, or 1 when |det J| <\n"
         "`min_abs_det` (or det J is not a number), the outputs then untouched; elsewhere the header\n"
         "defines " + macro_list + " as 0 and says why:\n\n"
         "```c\n" + task + "```\n<!-- end of the C ABI -->\n";
}

}  // namespace dynreg::gen
