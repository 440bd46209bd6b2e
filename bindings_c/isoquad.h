/* isoquad.h: the C API of the isoquad runtime (C99). Evaluates a reduced order model of a
 * shape family (a .iqrom file, formats/README.md) at parameter values: positions and normals
 * of an isotopological quad mesh, its uncertainty, and glTF/OBJ exports.
 *
 * Conventions
 *   - Every function that reads untrusted data (the open functions) verifies it fully and
 *     returns an error code; no function crashes on NULL, wrong sizes or NaN parameters.
 *   - The caller owns every buffer; sizes are counts of elements (floats, uint32s, doubles).
 *   - A model is immutable after opening: any number of threads may evaluate one model at
 *     the same time. iq_eval* allocate nothing.
 *   - Options structs are valid when zero-initialised; passing NULL means all defaults.
 *   - The optional allocator is passed per call and used for everything the model owns.
 */
#ifndef ISOQUAD_H
#define ISOQUAD_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#define IQ_API
#else
#define IQ_API __attribute__((visibility("default")))
#endif

/* Version of the runtime and of this API. The three parts are the project's version
   (project(isoquad VERSION ...) in CMakeLists.txt, which refuses to configure when they differ)
   and the shared library's SONAME is libisoquad_runtime.so.<major>. */
#define IQ_VERSION_MAJOR 1
#define IQ_VERSION_MINOR 1
#define IQ_VERSION_PATCH 0
/* One number for comparisons: major*1000 + minor*10 + patch (minor < 100, patch < 10), so
   1.1.0 is 1010. */
#define IQ_VERSION (IQ_VERSION_MAJOR * 1000 + IQ_VERSION_MINOR * 10 + IQ_VERSION_PATCH)
/* The ROM format major version this runtime reads. */
#define IQ_FORMAT_MAJOR 1
/* Most parameters a model may have (eval keeps per-parameter data on the stack). */
#define IQ_MAX_PARAMETERS 64
/* Most modes a model may have (eval keeps the coefficients on the stack). */
#define IQ_MAX_MODES 1024

typedef enum iq_status {
  IQ_OK = 0,
  IQ_ERR_NULL = 1,           /* a required pointer argument was NULL */
  IQ_ERR_SIZE = 2,           /* a buffer or count argument has the wrong size */
  IQ_ERR_ARGUMENT = 3,       /* an argument is invalid (index out of range, misaligned, ...) */
  IQ_ERR_PARAM_NAN = 4,      /* a parameter value is NaN or infinite */
  IQ_ERR_OUT_OF_RANGE = 5,   /* a parameter is outside its range under IQ_RANGE_ERROR */
  IQ_ERR_IO = 6,             /* the file cannot be opened, read or written */
  IQ_ERR_FORMAT = 7,         /* not a valid isoquad FlatBuffer (identifier, Verifier) */
  IQ_ERR_VERSION = 8,        /* the file's format_major is not IQ_FORMAT_MAJOR */
  IQ_ERR_INVALID = 9,        /* the buffer is well-formed but breaks an invariant */
  IQ_ERR_NO_MEMORY = 10,     /* the allocator failed */
  IQ_ERR_NO_VARIANCE = 11,   /* the model stores no kriging variance data */
  IQ_ERR_NONFINITE = 12,     /* (1.1) the result would not be finite: a mode coefficient is NaN
                                or infinite, or so large that float positions overflow (far
                                extrapolation); no geometry is written (iq_eval_coefficients
                                still writes the coefficients). iq_explain_eval names the
                                parameter(s) at fault */
  IQ_ERR_CHECKSUM = 13       /* (1.1) the file's integrity trailer is missing (truncated, or
                                written before 1.1) or its CRC-32C does not match the bytes */
} iq_status;

/* Returns a static, human-readable description of a status code. */
IQ_API const char* iq_status_message(iq_status status);

/* Returns the linked runtime's IQ_VERSION (compare with the header's to detect mismatch). */
IQ_API unsigned iq_version(void);

/* Detailed error of an open call: the status and a message naming the field at fault. */
typedef struct iq_error {
  iq_status status;
  char message[256];
} iq_error;

/* Optional allocator; alloc returns memory aligned to at least 16 bytes, or NULL. */
typedef struct iq_allocator {
  void* (*alloc)(void* user, size_t size);
  void (*free)(void* user, void* ptr);
  void* user;
} iq_allocator;

typedef struct iq_open_options {
  const iq_allocator* allocator; /* NULL: malloc/free */
  /* iq_open_memory only: non-zero = use the caller's bytes in place (they must stay alive and
     unchanged until iq_close and be 16-byte aligned); zero = copy them. */
  int borrow_memory;
  /* (1.1) non-zero = do not compute the CRC-32C of the bytes (the caller verified them, e.g.
     it mapped a file it checked itself); the trailer must still be present. Zero (default):
     every byte is checked, see formats/README.md "Integrity trailer". On LP64 this field
     takes what was padding in 1.0, so the struct size is unchanged; a 1.0 caller that did not
     zero the whole struct may skip the CRC by accident (never worse: the Verifier and the
     semantic checks still run). Rebuild callers against this header. */
  int skip_checksum;
} iq_open_options;

typedef struct iq_model iq_model;

/* Opens a .iqrom file (memory-mapped); returns IQ_OK and sets *out, or an error (+ err). */
IQ_API iq_status iq_open_file(const char* path, const iq_open_options* options,
                              iq_model** out, iq_error* err);
/* Opens a ROM from a memory buffer of `size` bytes; same checks as iq_open_file. */
IQ_API iq_status iq_open_memory(const void* data, size_t size, const iq_open_options* options,
                                iq_model** out, iq_error* err);
/* Releases a model (NULL is ignored). */
IQ_API void iq_close(iq_model* model);

/* ---- sizes and connectivity (0 for a NULL model) ---- */

/* Returns D, the number of parameters. */
IQ_API size_t iq_parameter_count(const iq_model* model);
/* Returns N, the number of vertices (positions buffers hold 3N floats). */
IQ_API size_t iq_vertex_count(const iq_model* model);
/* Returns the number of quads (4 indices each). */
IQ_API size_t iq_quad_count(const iq_model* model);
/* Returns the number of leftover triangles (3 indices each), usually 0. */
IQ_API size_t iq_triangle_count(const iq_model* model);
/* Returns K, the number of modes (coefficient vectors hold K doubles). */
IQ_API size_t iq_mode_count(const iq_model* model);
/* Returns n, the number of snapshots the model was built from. */
IQ_API size_t iq_snapshot_count(const iq_model* model);
/* Returns non-zero when the model stores kriging variance data. */
IQ_API int iq_has_variance(const iq_model* model);
/* Returns non-zero when the modes are stored 16-bit quantized. */
IQ_API int iq_is_quantized(const iq_model* model);
/* Returns the length unit string ("" if unknown; never NULL). */
IQ_API const char* iq_length_unit(const iq_model* model);
/* Returns metres per length unit (mm 0.001, cm, m, um, km, in, ft and their spelled-out names,
   any case), or 0 when the unit is empty or unknown. */
IQ_API double iq_metres_per_length_unit(const iq_model* model);

typedef struct iq_parameter_info {
  const char* name;      /* valid while the model is open */
  const char* unit;      /* "" if none */
  double min, max, default_value;
  double period;         /* 0: not cyclic */
} iq_parameter_info;

/* Fills *info for parameter `index` (< iq_parameter_count). */
IQ_API iq_status iq_get_parameter(const iq_model* model, size_t index, iq_parameter_info* info);
/* Returns the index of the parameter called `name`, or -1. */
IQ_API long iq_find_parameter(const iq_model* model, const char* name);
/* Writes the D default values into `params` (capacity `count` >= D). */
IQ_API iq_status iq_default_parameters(const iq_model* model, double* params, size_t count);

/* Copies the 4*quad_count quad indices (counter-clockwise) into `indices`. */
IQ_API iq_status iq_get_quads(const iq_model* model, uint32_t* indices, size_t count);
/* Copies the 3*triangle_count leftover triangle indices into `indices`. */
IQ_API iq_status iq_get_triangles(const iq_model* model, uint32_t* indices, size_t count);

/* Returns the verified FlatBuffers bytes of the model (for tools reading extra fields);
   `size` excludes the integrity trailer. */
IQ_API const void* iq_model_bytes(const iq_model* model, size_t* size);

/* ---- evaluation ---- */

typedef enum iq_range_policy {
  IQ_RANGE_CLAMP = 0,        /* clamp each parameter into [min, max]; flag IQ_EVAL_CLAMPED */
  IQ_RANGE_EXTRAPOLATE = 1,  /* evaluate outside the box; flag IQ_EVAL_EXTRAPOLATED */
  IQ_RANGE_ERROR = 2         /* return IQ_ERR_OUT_OF_RANGE */
} iq_range_policy;

/* Bits of the `flags` output of the eval functions. */
#define IQ_EVAL_CLAMPED 1u
#define IQ_EVAL_EXTRAPOLATED 2u

typedef struct iq_eval_options {
  iq_range_policy range_policy;
} iq_eval_options;

/* Computes the K mode coefficients c_k at parameter values `params` (D values, user units)
   into `coefficients` (capacity `coefficient_count` >= K). `flags` may be NULL. */
IQ_API iq_status iq_eval_coefficients(const iq_model* model, const double* params,
                                      size_t param_count, const iq_eval_options* options,
                                      double* coefficients, size_t coefficient_count,
                                      unsigned* flags);

/* Evaluates the geometry at `params` into `positions` (3N floats, xyz) and, if `normals` is
   not NULL, area-weighted unit vertex normals (3N floats). Allocates nothing. */
IQ_API iq_status iq_eval(const iq_model* model, const double* params, size_t param_count,
                         const iq_eval_options* options, float* positions,
                         size_t position_count, float* normals, size_t normal_count,
                         unsigned* flags);

/* Returns the status iq_eval would return at `params` (IQ_OK, IQ_ERR_SIZE, IQ_ERR_PARAM_NAN,
   IQ_ERR_OUT_OF_RANGE, IQ_ERR_NONFINITE, ...) and, in *err, a message naming the thing at fault:
   the parameter, its value and its range; for IQ_ERR_NONFINITE the parameter(s) outside their
   range whose values make the result non-finite. On IQ_OK the message lists the parameters the
   range policy clamped or extrapolated ("" when none), for a warning. Allocates nothing; costs one coefficient
   evaluation, plus one per parameter outside its range when the result is not finite. */
IQ_API iq_status iq_explain_eval(const iq_model* model, const double* params, size_t param_count,
                                 const iq_eval_options* options, iq_error* err);

/* Evaluates the geometry from K mode coefficients directly: mean + sum_k c_k mode_k. */
IQ_API iq_status iq_eval_from_coefficients(const iq_model* model, const double* coefficients,
                                           size_t coefficient_count, float* positions,
                                           size_t position_count, float* normals,
                                           size_t normal_count);

/* Computes area-weighted unit vertex normals of `positions` (3N floats) with the model's
   connectivity (isolated vertices get (0,0,1)). */
IQ_API iq_status iq_compute_normals(const iq_model* model, const float* positions,
                                    size_t position_count, float* normals, size_t normal_count);

/* Predicted uncertainty of the geometry at a parameter point, in length units. */
typedef struct iq_uncertainty {
  double kriging_rms;    /* sqrt(sum_k s2_k(x) / N): RMS over vertices of the predicted std */
  double truncation_rms; /* RMS error of truncating the POD at K modes (from the file) */
  double total_rms;      /* sqrt(kriging_rms^2 + truncation_rms^2) */
} iq_uncertainty;

/* Fills *out at `params`; IQ_ERR_NO_VARIANCE for RBF models or files without variance data.
   Allocates only when n > 512 (through the model's allocator). */
IQ_API iq_status iq_eval_uncertainty(const iq_model* model, const double* params,
                                     size_t param_count, const iq_eval_options* options,
                                     iq_uncertainty* out, unsigned* flags);

/* Fills `stddev` (N floats, length units) with each vertex's predicted standard deviation at
   `params`: sqrt(sum_k s2_k(x) |mode k at the vertex|^2), the map that iq_eval_uncertainty's
   kriging_rms averages (sum over vertices of stddev^2 = N kriging_rms^2; the truncation error
   is not known per vertex). IQ_ERR_NO_VARIANCE as there. Allocates only when n > 512. */
IQ_API iq_status iq_eval_vertex_uncertainty(const iq_model* model, const double* params,
                                            size_t param_count, const iq_eval_options* options,
                                            float* stddev, size_t count, unsigned* flags);

/* ---- exports (these allocate scratch memory through the model's allocator) ---- */

/* Sink for exported bytes: returns non-zero on success. */
typedef int (*iq_write_fn)(void* user, const void* data, size_t size);

/* Coordinate frame of the glTF exports (docs/gltf.md). */
typedef enum iq_gltf_frame {
  IQ_FRAME_GLTF = 0,   /* glTF's frame: +Y up, metres (vertices converted, see below) */
  IQ_FRAME_MODEL = 1   /* the model's coordinates and length unit, unchanged */
} iq_gltf_frame;

/* The model's up axis (a ROM does not store one; CAD data is usually +Z up). */
typedef enum iq_up_axis {
  IQ_UP_Z = 0,  /* +Z up: IQ_FRAME_GLTF maps (x, y, z) to (x, z, -y) */
  IQ_UP_Y = 1   /* +Y up already: no rotation */
} iq_up_axis;

typedef struct iq_export_options {
  iq_range_policy range_policy;
  /* Morph-target GLB only: non-zero = add an animation sweeping parameter
     `animate_parameter` from min to max (others at `params`), `keyframes` samples
     (0 = 33) over `duration_seconds` (0 = 4). */
  int animate;
  size_t animate_parameter;
  unsigned keyframes;
  double duration_seconds;
  /* GLB only (OBJ is written as stored). IQ_FRAME_GLTF (default): positions, normals and
     morph displacements are rotated from `model_up` to +Y and scaled to metres by the length
     unit (iq_length_unit: mm, cm, m, in, ft, ...; a model without a known unit is rotated
     but not scaled, and the file says so); the node's extras keep the unit, the model's up
     axis and the matrix back to model coordinates. IQ_FRAME_MODEL: as stored. */
  iq_gltf_frame frame;
  iq_up_axis model_up;
  /* > 0: metres per length unit, overriding the unit's (IQ_FRAME_GLTF only); 0: from the unit. */
  double metres_per_unit;
} iq_export_options;

/* Writes a GLB of the geometry at `params`: quads split into triangles, vertex normals, a PBR
   metallic-roughness material. */
IQ_API iq_status iq_write_glb(const iq_model* model, const double* params, size_t param_count,
                              const iq_export_options* options, iq_write_fn write, void* user);

/* Writes a GLB of the whole ROM as morph targets. The base shape (all weights 0) is the design
   centre: every parameter at its default value. Mode k gives two targets, "mode<k>+" and
   "mode<k>-", moving its coefficient from the centre's value to the largest / smallest value
   it takes over the parameter box, so every weight over the box lies in [0,1] and at most one
   of each pair is non-zero; each target has POSITION and NORMAL displacements. Weights are
   set for `params`; target names in mesh.extras.targetNames, coefficient ranges in
   mesh.extras.targets (docs/gltf.md); optionally an animation. */
IQ_API iq_status iq_write_morph_glb(const iq_model* model, const double* params,
                                    size_t param_count, const iq_export_options* options,
                                    iq_write_fn write, void* user);

/* Writes a Wavefront OBJ of the geometry at `params`: vertices in model order, quads kept. */
IQ_API iq_status iq_write_obj(const iq_model* model, const double* params, size_t param_count,
                              const iq_export_options* options, iq_write_fn write, void* user);

/* Convenience: iq_write_glb / iq_write_morph_glb / iq_write_obj into a file at `path`. The file
 * is written under a temporary name in the same folder and renamed over `path` when complete:
 * `path` holds either its old contents or the whole new export, never a partial one. */
IQ_API iq_status iq_write_glb_file(const iq_model* model, const double* params,
                                   size_t param_count, const iq_export_options* options,
                                   const char* path);
IQ_API iq_status iq_write_morph_glb_file(const iq_model* model, const double* params,
                                         size_t param_count, const iq_export_options* options,
                                         const char* path);
IQ_API iq_status iq_write_obj_file(const iq_model* model, const double* params,
                                   size_t param_count, const iq_export_options* options,
                                   const char* path);

/* ---- file integrity (formats/README.md, "Integrity trailer") ---- */

/* Size of the trailer every ROM file ends with: "IQCK" then the little-endian CRC-32C of all
   bytes before the CRC (the FlatBuffer and "IQCK"). */
#define IQ_TRAILER_SIZE 8

/* Returns the CRC-32C (Castagnoli) of `size` bytes continuing from `crc` (0 to start). */
IQ_API uint32_t iq_crc32c(uint32_t crc, const void* data, size_t size);
/* Writes the trailer a ROM writer appends after the `size` FlatBuffer bytes at `body`. */
IQ_API void iq_make_trailer(const void* body, size_t size, unsigned char trailer[IQ_TRAILER_SIZE]);
/* Returns IQ_OK when the `size` bytes at `data` end with a trailer matching them, else
   IQ_ERR_CHECKSUM with a message saying whether it is missing or does not match. */
IQ_API iq_status iq_check_trailer(const void* data, size_t size, iq_error* err);

#ifdef __cplusplus
}
#endif

#endif /* ISOQUAD_H */
