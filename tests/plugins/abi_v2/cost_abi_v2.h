/*
 * ABI 2 of cost_abi.h before the link kinematics were appended, kept verbatim so a test builds
 * a plugin against it: such plugins must keep loading.
 *
 * The binary interface between pemo and a cost plugin.
 *
 * Plain C on purpose: a plugin may be built by another compiler or standard library than pemo,
 * so nothing but C types, function pointers and status codes crosses this boundary. Plugin
 * authors normally do not use this file directly; cost_sdk.hpp implements it for a C++ class.
 *
 * A cost is J = Phi(t_f, final sample) + integral_0^t_f L(sample) dt. The plugin gives L and Phi
 * and their partial derivatives with respect to the sample's quantities; pemo does the
 * quadrature and all chain rules.
 *
 * Rules every implementation keeps:
 *  - pemo reads abi_version first, then struct_size, and calls nothing before both match.
 *  - Every function returns PEMO_COST_OK (0) or an error status, and on error writes a one-line,
 *    NUL-terminated message of at most err_len bytes (truncated) into err. No C++ exception
 *    leaves a function.
 *  - An object is used by one thread at a time; different objects may run concurrently.
 *  - All pointers passed in stay valid only for the duration of the call, except the names
 *    returned by wrench_joints, which the object owns until destroy.
 *
 * Versions: ABI 2 appends the joint limits to the sample and the declared parameters to the
 * descriptor. pemo still loads ABI 1 plugins (descriptor of PEMO_COST_DESCRIPTOR_V1_SIZE or
 * PEMO_COST_DESCRIPTOR_V1_HESSIAN_SIZE bytes): every struct only grew at its end, so what an
 * ABI 1 plugin reads and writes is where it always was.
 */
#ifndef PEMO_TEST_COST_ABI_V2_H
#define PEMO_TEST_COST_ABI_V2_H

#include <stddef.h>
#include <stdint.h>

/* Bumped on any change of the structs or function signatures below. */
#define PEMO_COST_ABI_VERSION 2

#define PEMO_COST_OK 0
#define PEMO_COST_ERROR 1

/* The plugin's only exported symbol; plugins build with hidden visibility. */
#define PEMO_COST_ENTRY_SYMBOL "pemo_cost_plugin_entry"
#if defined(_WIN32)
#define PEMO_COST_EXPORT __declspec(dllexport)
#else
#define PEMO_COST_EXPORT __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* What a cost may know about the model, given once at create. */
typedef struct pemo_cost_model_info {
  uint32_t nq;                    /* number of (active) joints */
  const char* const* joint_names; /* nq names, model joint order */
  double gravity[3];              /* [m/s^2], root frame */
  /* 9 * nq: row-major rotation of each joint's frame before its motion (the URDF <origin>
   * frame) relative to the root frame, evaluated at q = 0. */
  const double* joint_rotation;
  /* nq flags: 1 if that frame is fixed in the root frame (the joint's parent is the fixed
   * root), so joint_rotation holds for every q; 0 if it moves with q. */
  const int32_t* joint_frame_fixed;
} pemo_cost_model_info;

/* The joint limits in force for the problem (the URDF's <limit> after the problem file's
 * `limits:`), nq each in model joint order; +-infinity where a joint has none. */
typedef struct pemo_cost_limits {
  const double* position_lower; /* [rad | m] */
  const double* position_upper; /* [rad | m] */
  const double* velocity;       /* [rad/s | m/s] */
  const double* effort;         /* [N m | N] */
} pemo_cost_limits;

/* The quantities at one sample time. */
typedef struct pemo_cost_sample {
  double t; /* [s] */
  uint32_t nq;
  const double* q;   /* nq, [rad | m] */
  const double* qd;  /* nq, [rad/s | m/s] */
  const double* qdd; /* nq, [rad/s^2 | m/s^2] */
  const double* tau; /* nq, generalized joint forces [N m | N], rotor terms included */
  uint32_t n_wrench; /* number of joints returned by wrench_joints */
  /* 6 * n_wrench, in wrench_joints order: W_J = (fx, fy, fz [N], mx, my, mz [N m]) that J's
   * parent exerts on the subtree below J, moment about J's origin, both in J's frame before
   * J moves. */
  const double* wrench;
  const pemo_cost_limits* limits; /* ABI 2 */
} pemo_cost_sample;

/* Partial derivatives of L (or Phi); same layout as pemo_cost_sample; zeroed by pemo. */
typedef struct pemo_cost_sample_grad {
  double t;
  double* q;
  double* qd;
  double* qdd;
  double* tau;
  double* wrench;
} pemo_cost_sample_grad;

/* Types of a declared parameter's value. */
#define PEMO_COST_PARAM_NUMBER 1  /* a number */
#define PEMO_COST_PARAM_INTEGER 2 /* an integer */
#define PEMO_COST_PARAM_BOOLEAN 3 /* true or false */
#define PEMO_COST_PARAM_STRING 4  /* a text */
#define PEMO_COST_PARAM_NUMBERS 5 /* a list of numbers */
#define PEMO_COST_PARAM_STRINGS 6 /* a list of texts */

/* One parameter a cost takes. pemo checks a problem file's cost.parameters against the list
 * (unknown key, wrong type, missing required one) before create, and passes create the
 * parameters with the defaults of absent ones filled in. */
typedef struct pemo_cost_parameter {
  const char* name;
  int32_t type; /* PEMO_COST_PARAM_* */
  /* JSON text of the default; NULL: the parameter is required; "null": optional, the plugin
   * derives its default (from the model, say) as doc says. */
  const char* default_json;
  const char* doc; /* one line, with the unit */
} pemo_cost_parameter;

typedef struct pemo_cost_descriptor {
  uint32_t abi_version;          /* PEMO_COST_ABI_VERSION the plugin was built with */
  uint32_t struct_size;          /* sizeof(pemo_cost_descriptor) in the plugin */
  const char* name;              /* cost name, e.g. "joint_load" */
  const char* version;           /* plugin version, free text, e.g. "1.0.0" */
  const char* build_fingerprint; /* compiler, C++ ABI, pointer size, SDK ABI version */

  /* params_json: a JSON object (the cost parameters of the problem file). */
  int (*create)(const char* params_json, const pemo_cost_model_info* model, void** out, char* err,
                size_t err_len);
  /* Never fails; called exactly once per created object. */
  void (*destroy)(void* self);
  /* Joints whose wrenches the cost reads (and whose gradients it writes), by name. */
  int (*wrench_joints)(void* self, uint32_t* count, const char* const** names, char* err,
                       size_t err_len);
  int (*running)(void* self, const pemo_cost_sample* sample, double* value,
                 pemo_cost_sample_grad* grad, char* err, size_t err_len);
  /* *out = 1 if the cost has a terminal term Phi. */
  int (*has_terminal)(void* self, int32_t* out, char* err, size_t err_len);
  /* Phi evaluated at the final sample (t = t_f). */
  int (*terminal)(void* self, const pemo_cost_sample* final_sample, double* value,
                  pemo_cost_sample_grad* grad, char* err, size_t err_len);

  /* Optional second derivatives, appended: a descriptor of the first layout ends before them
   * (struct_size == PEMO_COST_DESCRIPTOR_V1_SIZE) and still loads; so does a NULL pointer. The
   * Hessian of L (running_hessian) or Phi (terminal_hessian) with respect to the sample's
   * quantities z = (t, q, qd, qdd, tau, wrench) in that order, n_z = 1 + 4 nq + 6 n_wrench:
   * hess is n_z * n_z doubles, column-major, zeroed by pemo; write the whole symmetric matrix.
   * *supplied = 0 says the cost has none after all (pemo then differentiates the gradient). */
  int (*running_hessian)(void* self, const pemo_cost_sample* sample, double* hess,
                         int32_t* supplied, char* err, size_t err_len);
  int (*terminal_hessian)(void* self, const pemo_cost_sample* final_sample, double* hess,
                          int32_t* supplied, char* err, size_t err_len);

  /* ABI 2: the parameters the cost takes, static data of the plugin. parameters == NULL
   * declares nothing (the plugin checks its own); n_parameters == 0 with a non-NULL pointer
   * declares that it takes none. */
  uint32_t n_parameters;
  const pemo_cost_parameter* parameters;
} pemo_cost_descriptor;

/* struct_size of ABI 1 descriptors: without, and with, the optional second derivatives. */
#define PEMO_COST_DESCRIPTOR_V1_SIZE offsetof(pemo_cost_descriptor, running_hessian)
#define PEMO_COST_DESCRIPTOR_V1_HESSIAN_SIZE offsetof(pemo_cost_descriptor, n_parameters)

typedef const pemo_cost_descriptor* (*pemo_cost_entry_fn)(void);

/* Defined by each plugin (PEMO_COST_PLUGIN in cost_sdk.hpp does it). */
PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void);

#ifdef __cplusplus
}
#endif

/* Compiler and ABI facts that must agree for C++-side assumptions (informational for a C ABI;
 * `pemo plugins` shows it so a user can tell where a library came from). */
#define PEMO_COST_STR2(x) #x
#define PEMO_COST_STR(x) PEMO_COST_STR2(x)
#if defined(__clang__)
#define PEMO_COST_COMPILER "clang " __clang_version__
#elif defined(__GNUC__)
#define PEMO_COST_COMPILER "gcc " __VERSION__
#else
#define PEMO_COST_COMPILER "unknown"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define PEMO_COST_CXX11_ABI PEMO_COST_STR(_GLIBCXX_USE_CXX11_ABI)
#else
#define PEMO_COST_CXX11_ABI "n/a"
#endif
#define PEMO_COST_BUILD_FINGERPRINT \
  PEMO_COST_COMPILER                \
  "; cxx11abi=" PEMO_COST_CXX11_ABI \
  "; ptr=" PEMO_COST_STR(__SIZEOF_POINTER__) "; abi=" PEMO_COST_STR(PEMO_COST_ABI_VERSION)

#endif /* PEMO_TEST_COST_ABI_V2_H */
