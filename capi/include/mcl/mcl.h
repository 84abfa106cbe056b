/* mcl.h — the C API of the MCL vehicle generator (libmcl, CMake target MCL::c).
 *
 *   mcl_program* program = NULL;
 *   if (mcl_program_load_file("car.mcl", NULL, &program) != MCL_OK) { puts(mcl_last_error()); ... }
 *   if (!mcl_program_may_generate(program)) { list mcl_program_diagnostic(program, i) ... }
 *   mcl_program_set_float(program, "length", 4.2);
 *   mcl_result* result = NULL;
 *   mcl_program_generate(program, 42, MCL_GENERATE_DEFAULT, &result);
 *   const uint8_t* glb; size_t size;
 *   mcl_result_glb(result, &glb, &size);          // the .glb mcl-gen writes for the same input
 *   mcl_result_free(result);
 *   mcl_program_free(program);
 *
 * Rules that hold for every function (docs/c-api.md):
 *   - Errors: functions return an mcl_status; those that return a pointer or a count return
 *     NULL or 0 on error. Either way mcl_last_error() then says why, for the calling thread,
 *     until its next call into this library. No C++ exception ever leaves a function of this
 *     header.
 *   - Ownership: every pointer a function hands out is owned by the handle it came from and
 *     stays valid until that handle is freed; a result stays valid after its program is freed.
 *     The caller frees only handles, each with its own free function. Whatever the caller
 *     passes in is copied. Strings are UTF-8 and NUL-terminated.
 *   - Threads: distinct handles may be used from distinct threads at the same time. One program
 *     handle must not be used by two threads at once (it keeps the generator's scratch memory);
 *     one result handle may be read by any number of threads at once.
 */
#ifndef MCL_MCL_H
#define MCL_MCL_H

#include <stddef.h>
#include <stdint.h>

#include "mcl/mcl_version.h" /* MCL_VERSION_MAJOR, _MINOR, _PATCH, _STRING, MCL_VERSION_NUMBER */

#if defined(_WIN32)
#if defined(MCL_BUILDING_LIBRARY)
#define MCL_API __declspec(dllexport)
#else
#define MCL_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define MCL_API __attribute__((visibility("default")))
#else
#define MCL_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- version ------------------------------------------------------------------------------- */

/* The library's version as MCL_VERSION_NUMBER encodes it (major * 10000 + minor * 100 + patch).
 * A program built against a header of the same major version may use the library. */
MCL_API uint32_t mcl_version(void);
/* "1.1.0"; static storage. */
MCL_API const char* mcl_version_string(void);

/* ---- errors -------------------------------------------------------------------------------- */

typedef enum mcl_status {
  MCL_OK = 0,
  MCL_ERROR_INVALID_ARGUMENT = 1,   /* a NULL pointer where one is required, an index past the end, a bad colour */
  MCL_ERROR_NOT_FOUND = 2,          /* the rule file (the root of a load) cannot be read */
  MCL_ERROR_CONFIGURATION = 3,      /* a configuration file (.mcl-check.json) was refused, as by every tool */
  MCL_ERROR_PROGRAM_HAS_ERRORS = 4, /* the program has errors, so it may not be generated */
  MCL_ERROR_UNKNOWN_ATTRIBUTE = 5,  /* no attribute of that name */
  MCL_ERROR_ATTRIBUTE_TYPE = 6,     /* the value does not fit the attribute's type */
  MCL_ERROR_OUT_OF_RANGE = 7,       /* the value lies outside the attribute's range */
  MCL_ERROR_GENERATION = 8,         /* generation stopped: a limit, a negative quantity, ... (MCL202-MCL208) */
  MCL_ERROR_BUFFER_TOO_SMALL = 9,   /* a caller's buffer is too small; the size needed is returned */
  MCL_ERROR_OUT_OF_MEMORY = 10,
  MCL_ERROR_INTERNAL = 11,          /* a defect of the library; the message says what happened */
  MCL_STATUS_FORCE_32BIT = 0x7fffffff /* not a status: keeps the enum 32 bits wide with every compiler */
} mcl_status;

/* "MCL_OK", "MCL_ERROR_NOT_FOUND", ...; static storage; "MCL_ERROR_UNKNOWN" for other values. */
MCL_API const char* mcl_status_name(mcl_status status);

/* The status and message of the calling thread's most recent call into this library: MCL_OK
 * and "" after a call that succeeded. The message is owned by the library and valid until the
 * thread's next call. Messages of errors with a place read "file:line:column: error[MCL002]: …". */
MCL_API mcl_status mcl_last_status(void);
MCL_API const char* mcl_last_error(void);

/* ---- locations and diagnostics ------------------------------------------------------------- */

typedef struct mcl_location {
  const char* file;      /* absolute path of the rule file; NULL when there is no place in a rule file */
  uint32_t begin_offset; /* byte offsets into the file, [begin, end) */
  uint32_t end_offset;
  uint32_t begin_line;   /* 1-based; columns count UTF-8 bytes, 1-based; all 0 when file is NULL */
  uint32_t begin_column;
  uint32_t end_line;
  uint32_t end_column;
} mcl_location;

typedef enum mcl_severity {
  MCL_SEVERITY_ERROR = 0,
  MCL_SEVERITY_WARNING = 1,
  MCL_SEVERITY_INFO = 2,
  MCL_SEVERITY_HINT = 3,
  MCL_SEVERITY_FORCE_32BIT = 0x7fffffff
} mcl_severity;

typedef struct mcl_diagnostic {
  const char* code;    /* "MCL002" (docs/diagnostics.md) */
  mcl_severity severity;
  const char* message; /* "unknown rule 'Whel'; did you mean 'Wheel'?" */
  mcl_location location;
  const char* text;    /* the line mcl-check --format gcc prints: "car.mcl:3:5: error[MCL002]: …" */
} mcl_diagnostic;

/* ---- loading ------------------------------------------------------------------------------- */

typedef struct mcl_program mcl_program;

typedef enum mcl_file_kind {
  MCL_FILE_RULES = 0, /* a rule file: the root of mcl_program_load_file, or an include */
  MCL_FILE_PART = 1,  /* a model part (.glb, .gltf, .dae) */
  MCL_FILE_KIND_FORCE_32BIT = 0x7fffffff
} mcl_file_kind;

typedef enum mcl_read_result {
  MCL_READ_OK = 0,        /* the contents were given with mcl_file_contents_set */
  MCL_READ_NOT_FOUND = 1, /* no such file (reported as the tools report a missing file) */
  MCL_READ_FROM_DISK = 2, /* not the loader's: read the file from disk */
  MCL_READ_RESULT_FORCE_32BIT = 0x7fffffff
} mcl_read_result;

/* Receives the bytes of one file inside a loader callback; valid only during that call. */
typedef struct mcl_file_contents mcl_file_contents;
/* Copies `size` bytes of `data` (NULL allowed when size is 0); a second call replaces them. */
MCL_API mcl_status mcl_file_contents_set(mcl_file_contents* contents, const void* data, size_t size);

/* Supplies rule files and parts instead of the disk. `path` is absolute and normalised, as the
 * rule file's paths resolve (relative to the including file; a model path without an extension
 * is offered as .glb, .gltf and .dae in that order until one is not MCL_READ_NOT_FOUND). Called
 * only while mcl_program_load_* runs, possibly from threads of the library, but never twice at
 * once for one load. A path may be asked for more than once and must get the same answer.
 * Unknown return values count as MCL_READ_NOT_FOUND. */
typedef mcl_read_result (*mcl_read_fn)(void* user_data, mcl_file_kind kind, const char* path,
                                       mcl_file_contents* contents);

typedef struct mcl_load_options {
  /* sizeof(mcl_load_options) of the caller's header: fields past it take their defaults, so a
   * program built against an older header keeps working with a newer library. */
  size_t struct_size;
  mcl_read_fn read;     /* NULL: every file from disk */
  void* read_user_data; /* passed to `read` */
  /* Folders that include and model paths may reach besides the rule file's own (mcl-gen
   * --allow-root, MCL019). `allowed_root_count` strings, copied during the load. */
  const char* const* allowed_roots;
  size_t allowed_root_count;
  /* Nonzero (the default): the .mcl-check.json files that apply to the rule file are read, as
   * every tool reads them (severities, suppressions, allowed roots). 0: none is read. */
  int read_configuration;
} mcl_load_options;

/* Fills `options` with the defaults (struct_size set, disk, configuration read). */
MCL_API void mcl_load_options_init(mcl_load_options* options);

/* Loads, analyses and (when it has no error) prepares the program whose root is `path`.
 * `options` may be NULL (the defaults). On MCL_OK `*program` is a new handle, also when the
 * program has errors: its diagnostics say which, and mcl_program_may_generate() is 0. On any
 * other status `*program` is NULL: MCL_ERROR_NOT_FOUND when the root cannot be read,
 * MCL_ERROR_CONFIGURATION when a configuration file is refused. */
MCL_API mcl_status mcl_program_load_file(const char* path, const mcl_load_options* options, mcl_program** program);

/* The same for a rule file held in memory: `size` bytes of `text` (copied). `path` (may be NULL:
 * "program.mcl" in the current folder) is where the text is taken to live: includes and model
 * paths resolve relative to it, the configuration is looked up from it and diagnostics name it.
 * The root itself is never read from disk or from the loader. */
MCL_API mcl_status mcl_program_load_text(const char* text, size_t size, const char* path,
                                         const mcl_load_options* options, mcl_program** program);

/* Frees the program and everything it handed out (diagnostics, attributes). NULL is ignored.
 * Results generated from it stay valid. */
MCL_API void mcl_program_free(mcl_program* program);

/* 1 when the program may be generated (no error left after the configuration and suppressions,
 * the rule every tool applies), else 0 (also for NULL). */
MCL_API int mcl_program_may_generate(const mcl_program* program);

/* The findings, as mcl-check reports them for the same file and configuration, sorted by file and
 * position; then, when a rendered part could not be loaded while preparing, that error (MCL207). */
MCL_API size_t mcl_program_diagnostic_count(const mcl_program* program);
/* NULL when `index` is not below mcl_program_diagnostic_count(). Owned by the program. */
MCL_API const mcl_diagnostic* mcl_program_diagnostic(const mcl_program* program, size_t index);

/* ---- attributes ---------------------------------------------------------------------------- */

typedef enum mcl_attribute_type {
  MCL_TYPE_INT = 0,
  MCL_TYPE_FLOAT = 1,
  MCL_TYPE_BOOL = 2,
  MCL_TYPE_ENUM = 3,   /* MCL 1.2: the value is the index of one of the enum's values (min 0, max count - 1) */
  MCL_TYPE_FORCE_32BIT = 0x7fffffff
} mcl_attribute_type;

typedef enum mcl_attribute_origin {
  MCL_ORIGIN_DECLARED = 0, /* `attr` in a rule file */
  MCL_ORIGIN_BUILTIN = 1,  /* supplied by the language (spec) */
  MCL_ORIGIN_SHAPE_KEY = 2, /* a shape key of a rendered part */
  MCL_ORIGIN_FORCE_32BIT = 0x7fffffff
} mcl_attribute_origin;

typedef struct mcl_attribute {
  const char* name;
  mcl_attribute_type type;
  mcl_attribute_origin origin;
  int has_range;        /* 1: [min, max] bounds every value */
  double min, max;
  double default_value; /* bools: 0 or 1 */
  mcl_location location; /* the declaration; file NULL for built-ins and shape keys */
  const char* doc;      /* the doc comment, "" when none */
  /* The values of an enum attribute (MCL_TYPE_ENUM), by index; NULL and 0 for other types. */
  const char* const* enum_values;
  size_t enum_value_count;
} mcl_attribute;

/* The program's attributes in mcl-gen --attrs order (declared, built-in, shape keys). A program
 * that may not be generated has none. */
MCL_API size_t mcl_program_attribute_count(const mcl_program* program);
/* NULL when `index` is past the end. Owned by the program. */
MCL_API const mcl_attribute* mcl_program_attribute(const mcl_program* program, size_t index);
/* NULL (status MCL_ERROR_UNKNOWN_ATTRIBUTE, with a "did you mean") when there is none. */
MCL_API const mcl_attribute* mcl_program_find_attribute(const mcl_program* program, const char* name);

/* Sets the value the next generations use (until set again or mcl_program_reset_values). The
 * value is checked as mcl-gen --set checks it: MCL_ERROR_UNKNOWN_ATTRIBUTE, MCL_ERROR_ATTRIBUTE_TYPE
 * (a bool that is not 0/1, an int that is not whole, not finite, or a setter of another kind:
 * mcl_program_set_bool on a number, a number setter on a bool), MCL_ERROR_OUT_OF_RANGE; the
 * earlier value is then kept. MCL_ERROR_PROGRAM_HAS_ERRORS on a program that may not be generated. */
MCL_API mcl_status mcl_program_set_float(mcl_program* program, const char* name, double value);
MCL_API mcl_status mcl_program_set_int(mcl_program* program, const char* name, int64_t value);
MCL_API mcl_status mcl_program_set_bool(mcl_program* program, const char* name, int value);
/* `value` as mcl-gen --set name=value reads it: "true", "false" or a number, for any type, or
 * (MCL 1.2) the name of one of an enum attribute's values. */
MCL_API mcl_status mcl_program_set_text(mcl_program* program, const char* name, const char* value);
/* The value the next generation uses: the one set, else the default. */
MCL_API mcl_status mcl_program_get_value(const mcl_program* program, const char* name, double* value);
/* Every attribute back to its default. */
MCL_API mcl_status mcl_program_reset_values(mcl_program* program);
/* The colours paint-layer white and black become, "#rrggbb" (sRGB) as mcl-gen --primary and
 * --secondary; NULL keeps that colour. MCL_ERROR_INVALID_ARGUMENT for any other text. */
MCL_API mcl_status mcl_program_set_colors(mcl_program* program, const char* primary, const char* secondary);

/* The limits of every generation, as mcl-gen --max-depth, --max-containers and --max-triangles
 * (defaults 64, 100000 and 5000000); 0 keeps that limit as it is. A generation that reaches one
 * fails with MCL_ERROR_GENERATION (MCL202, MCL203, MCL204), so a real-time application can bound
 * what one vehicle costs. */
MCL_API mcl_status mcl_program_set_limits(mcl_program* program, uint32_t max_depth, uint32_t max_containers,
                                          uint64_t max_triangles);

/* ---- generating ---------------------------------------------------------------------------- */

typedef struct mcl_result mcl_result;

enum {
  MCL_GENERATE_DEFAULT = 0,
  MCL_GENERATE_RANDOMIZE = 1u << 0,       /* mcl-gen --randomize: attributes not set drawn from the seed */
  MCL_GENERATE_KEEP_MORPHS = 1u << 1,     /* mcl-gen --keep-morphs */
  MCL_GENERATE_ORIGINAL_COLORS = 1u << 2  /* mcl-gen --original-colors */
};

/* Generates one vehicle from the values set, `seed` and `flags` (the MCL_GENERATE_ values or'ed).
 * The same program, values, seed and flags give the same bytes, also as mcl-gen writes them. On
 * MCL_OK `*result` is a new handle that the caller frees with mcl_result_free; on any other
 * status it is NULL: MCL_ERROR_PROGRAM_HAS_ERRORS (the message names the first error),
 * MCL_ERROR_GENERATION (the message lists the generator's errors, e.g. MCL204 for a limit). */
MCL_API mcl_status mcl_program_generate(mcl_program* program, uint64_t seed, uint32_t flags, mcl_result** result);

/* Generates into a caller-owned buffer: `*size` receives the .glb's size; the bytes are written
 * when it is at most `capacity` (`buffer` may be NULL when `capacity` is 0), else nothing is
 * written and the status is MCL_ERROR_BUFFER_TOO_SMALL. Calling again with a large enough buffer
 * and the same input writes the same bytes without generating again. */
MCL_API mcl_status mcl_program_generate_glb(mcl_program* program, uint64_t seed, uint32_t flags, void* buffer,
                                            size_t capacity, size_t* size);

/* NULL is ignored. */
MCL_API void mcl_result_free(mcl_result* result);

/* The .glb bytes, owned by the result. */
MCL_API mcl_status mcl_result_glb(const mcl_result* result, const uint8_t** data, size_t* size);
/* Copies the .glb into a caller's buffer; the size query and buffer-too-small rule of
 * mcl_program_generate_glb. */
MCL_API mcl_status mcl_result_copy_glb(const mcl_result* result, void* buffer, size_t capacity, size_t* size);

/* One rendered part. Positions and normals are in its node's frame (+Y up, +Z front, +X left,
 * metres; scale and mirror already applied); `transform` takes them to the vehicle's frame. */
typedef struct mcl_mesh {
  const char* name;         /* the model's name in the rule file */
  const char* rule;         /* the rule whose container rendered it */
  uint32_t node;            /* the part's node in the .glb (its parent is its container's node) */
  size_t vertex_count;
  const float* positions;   /* vertex_count x 3 */
  const float* normals;     /* vertex_count x 3 */
  const float* colors;      /* vertex_count x 4, linear RGBA */
  size_t index_count;       /* 3 per triangle, counter-clockwise seen from outside */
  const uint32_t* indices;
  float transform[16];      /* column-major 4x4: node frame -> vehicle frame (the .glb's world matrix) */
} mcl_mesh;

MCL_API size_t mcl_result_mesh_count(const mcl_result* result);
/* NULL when `index` is past the end. Owned by the result. */
MCL_API const mcl_mesh* mcl_result_mesh(const mcl_result* result, size_t index);
/* Triangles over all meshes, and containers (glTF nodes that are not parts). */
MCL_API size_t mcl_result_triangle_count(const mcl_result* result);
MCL_API size_t mcl_result_container_count(const mcl_result* result);

#ifdef __cplusplus
}
#endif

#endif /* MCL_MCL_H */
