/* The C API (mcl.h) from plain C: every function's success path and every error path, the .glb
 * compared byte for byte with what mcl-gen writes for the same file, values and seed, the loader
 * callback, and distinct handles on two threads at once. Exit status 0 when every check passes.
 * Diagnostics are compared with the annotations of the fixture (`// ^^^ error[MCL001]: …`). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mcl/mcl.h"

static int failures = 0;
static int checks = 0;

#define CHECK(condition)                                                                     \
  do {                                                                                       \
    ++checks;                                                                                \
    if (!(condition)) {                                                                      \
      ++failures;                                                                            \
      fprintf(stderr, "%s:%d: CHECK(%s) failed; last error: %s\n", __FILE__, __LINE__, #condition, \
              mcl_last_error());                                                             \
    }                                                                                        \
  } while (0)

#define CHECK_STATUS(call, expected)                                                               \
  do {                                                                                             \
    mcl_status status_ = (call);                                                                   \
    ++checks;                                                                                      \
    if (status_ != (expected)) {                                                                   \
      ++failures;                                                                                  \
      fprintf(stderr, "%s:%d: %s returned %s, expected %s; last error: %s\n", __FILE__, __LINE__, \
              #call, mcl_status_name(status_), mcl_status_name(expected), mcl_last_error());       \
    } else if (mcl_last_status() != status_) {                                                     \
      ++failures;                                                                                  \
      fprintf(stderr, "%s:%d: mcl_last_status() is %s after %s\n", __FILE__, __LINE__,            \
              mcl_status_name(mcl_last_status()), #call);                                          \
    }                                                                                              \
  } while (0)

#define CHECK_ERROR_MENTIONS(text) CHECK(strstr(mcl_last_error(), (text)) != NULL)

static const char* source(const char* relative) {
  static char paths[8][1024];
  static int next = 0;
  char* path = paths[next++ % 8];
  snprintf(path, sizeof paths[0], "%s/%s", MCL_SOURCE_DIR, relative);
  return path;
}

/* The whole file, or NULL; `*size` gets its length. The caller frees it. */
static unsigned char* read_file(const char* path, size_t* size) {
  FILE* file = fopen(path, "rb");
  if (!file) return NULL;
  fseek(file, 0, SEEK_END);
  long length = ftell(file);
  fseek(file, 0, SEEK_SET);
  unsigned char* bytes = malloc(length > 0 ? (size_t)length : 1);
  *size = fread(bytes, 1, (size_t)length, file);
  fclose(file);
  return bytes;
}

static char temp_dir[256];

static void make_temp_dir(void) {
  const char* base = getenv("TMPDIR");
  snprintf(temp_dir, sizeof temp_dir, "%s/mcl-capi-test-XXXXXX", base && *base ? base : "/tmp");
  if (!mkdtemp(temp_dir)) {
    perror("mkdtemp");
    exit(2);
  }
}

static void remove_temp_dir(void) {
  char command[512];
  snprintf(command, sizeof command, "rm -rf '%s'", temp_dir);
  if (system(command) != 0) fprintf(stderr, "could not remove %s\n", temp_dir);
}

/* ---- annotations: `//   ^^^ error[MCL001]: message prefix` under the offending text ---- */

typedef struct expectation {
  unsigned line, column, length; /* 1-based line and column of the annotated text */
  char severity[16];
  char code[16];
  char message[256];
} expectation;

static size_t read_expectations(const char* path, expectation* out, size_t capacity) {
  size_t size = 0, count = 0;
  unsigned char* text = read_file(path, &size);
  if (!text) return 0;
  unsigned line = 0, target = 0;
  for (size_t start = 0; start < size;) {
    size_t end = start;
    while (end < size && text[end] != '\n') ++end;
    ++line;
    const char* at = (const char*)text + start;
    const size_t length = end - start;
    const char* carets = memchr(at, '^', length);
    int annotation = length > 2 && at[0] == '/' && at[1] == '/' && carets != NULL;
    for (const char* c = at + 2; annotation && c < carets; ++c) annotation = *c == ' ';
    if (!annotation) {
      target = line;
    } else if (count < capacity) {
      expectation* e = &out[count++];
      memset(e, 0, sizeof *e);
      e->line = target;
      e->column = (unsigned)(carets - at) + 1;
      while (carets[e->length] == '^') ++e->length;
      char rest[512] = {0};
      memcpy(rest, carets + e->length, (size_t)(at + length - (carets + e->length)) < sizeof rest - 1
                                           ? (size_t)(at + length - (carets + e->length))
                                           : sizeof rest - 1);
      if (sscanf(rest, " %15[a-z][%15[A-Z0-9]]: %255[^\n]", e->severity, e->code, e->message) < 2)
        fprintf(stderr, "%s:%u: an annotation that does not read 'severity[CODE]: message'\n", path, line);
    }
    start = end + 1;
  }
  free(text);
  return count;
}

static const char* severity_name(mcl_severity severity) {
  switch (severity) {
    case MCL_SEVERITY_ERROR: return "error";
    case MCL_SEVERITY_WARNING: return "warning";
    case MCL_SEVERITY_INFO: return "info";
    case MCL_SEVERITY_HINT: return "hint";
    case MCL_SEVERITY_FORCE_32BIT: break;
  }
  return "?";
}

/* The program's findings in the root file equal the fixture's annotations. */
static void check_diagnostics_match_annotations(const mcl_program* program, const char* path) {
  expectation expected[32];
  const size_t count = read_expectations(path, expected, 32);
  CHECK(count > 0);
  CHECK(mcl_program_diagnostic_count(program) == count);
  for (size_t i = 0; i < count; ++i) {
    const expectation* e = &expected[i];
    int found = 0;
    for (size_t d = 0; d < mcl_program_diagnostic_count(program); ++d) {
      const mcl_diagnostic* diagnostic = mcl_program_diagnostic(program, d);
      const mcl_location* where = &diagnostic->location;
      if (strcmp(diagnostic->code, e->code) == 0 && strcmp(severity_name(diagnostic->severity), e->severity) == 0 &&
          where->file != NULL && where->begin_line == e->line && where->begin_column == e->column &&
          where->end_offset - where->begin_offset == e->length &&
          strncmp(diagnostic->message, e->message, strlen(e->message)) == 0)
        found = 1;
    }
    if (!found) {
      ++failures;
      fprintf(stderr, "%s:%u:%u: expected %s[%s]: %s (length %u); the program reports:\n", path, e->line, e->column,
              e->severity, e->code, e->message, e->length);
      for (size_t d = 0; d < mcl_program_diagnostic_count(program); ++d)
        fprintf(stderr, "  %s\n", mcl_program_diagnostic(program, d)->text);
    }
    ++checks;
  }
}

/* ---- the pieces of the API ---- */

static void test_version(void) {
  CHECK(mcl_version() == MCL_VERSION_NUMBER);
  CHECK(strcmp(mcl_version_string(), MCL_VERSION_STRING) == 0);
  CHECK(strcmp(mcl_status_name(MCL_ERROR_BUFFER_TOO_SMALL), "MCL_ERROR_BUFFER_TOO_SMALL") == 0);
  CHECK(strcmp(mcl_status_name((mcl_status)999), "MCL_ERROR_UNKNOWN") == 0);
}

static void test_load_errors(void) {
  mcl_program* program = (mcl_program*)&program; /* must be reset to NULL on failure */
  CHECK_STATUS(mcl_program_load_file(source("tests/capi/fixtures/no_such_file.mcl"), NULL, &program),
               MCL_ERROR_NOT_FOUND);
  CHECK(program == NULL);
  CHECK_ERROR_MENTIONS("no_such_file.mcl");

  CHECK_STATUS(mcl_program_load_file(NULL, NULL, &program), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_ERROR_MENTIONS("path is NULL");
  CHECK_STATUS(mcl_program_load_file("", NULL, &program), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_load_file(source("examples/hatchback/hatchback.mcl"), NULL, NULL),
               MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_load_text(NULL, 5, NULL, NULL, &program), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_load_text("start A;", 8, NULL, NULL, NULL), MCL_ERROR_INVALID_ARGUMENT);
  mcl_load_options options;
  memset(&options, 0, sizeof options); /* struct_size not set */
  CHECK_STATUS(mcl_program_load_file(source("examples/hatchback/hatchback.mcl"), &options, &program),
               MCL_ERROR_INVALID_ARGUMENT);
  CHECK_ERROR_MENTIONS("struct_size");
  mcl_load_options_init(&options);
  options.allowed_root_count = 1; /* but no array */
  CHECK_STATUS(mcl_program_load_file(source("examples/hatchback/hatchback.mcl"), &options, &program),
               MCL_ERROR_INVALID_ARGUMENT);

  /* A refused configuration stops the load, as it stops every tool. */
  char path[512];
  snprintf(path, sizeof path, "%s/.mcl-check.json", temp_dir);
  FILE* config = fopen(path, "w");
  fputs("{ \"severity\": { \"MCL103\": \"loud\" } }\n", config);
  fclose(config);
  snprintf(path, sizeof path, "%s/car.mcl", temp_dir);
  const char* rules = "attr float unused (0, 1, 0.5);\nstart Car;\nCar -> container(1, 1, 1, Car) * 0;\n";
  CHECK_STATUS(mcl_program_load_text(rules, strlen(rules), path, NULL, &program), MCL_ERROR_CONFIGURATION);
  CHECK_ERROR_MENTIONS(".mcl-check.json");
  CHECK(program == NULL);
  /* Without configuration files the same text loads. */
  mcl_load_options_init(&options);
  options.read_configuration = 0;
  CHECK_STATUS(mcl_program_load_text(rules, strlen(rules), path, &options, &program), MCL_OK);
  mcl_program_free(program);
  CHECK(mcl_last_status() == MCL_OK);
  CHECK(strcmp(mcl_last_error(), "") == 0);
}

/* Loads a fixture and checks its verdict and its findings against its annotations; NULL when it
 * does not load. */
static mcl_program* load_fixture(const char* path, int may_generate) {
  mcl_program* program = NULL;
  CHECK_STATUS(mcl_program_load_file(path, NULL, &program), MCL_OK);
  if (!program) return NULL;
  CHECK(mcl_program_may_generate(program) == may_generate);
  check_diagnostics_match_annotations(program, path);
  return program;
}

static void test_syntax_error(void) {
  mcl_program* program = load_fixture(source("tests/capi/fixtures/syntax_error.mcl"), 0);
  if (!program) return;
  const mcl_diagnostic* first = mcl_program_diagnostic(program, 0);
  CHECK(first != NULL && strstr(first->text, "syntax_error.mcl:6:") != NULL && strstr(first->text, "error[MCL001]"));
  CHECK(first != NULL && first->location.file != NULL && strstr(first->location.file, "syntax_error.mcl") != NULL);
  CHECK(mcl_program_diagnostic(program, 99) == NULL);
  CHECK(mcl_last_status() == MCL_ERROR_INVALID_ARGUMENT);
  CHECK_ERROR_MENTIONS("out of range");

  /* The same verdict as mcl-gen: nothing is generated, and the first error is named. */
  mcl_result* result = (mcl_result*)&result;
  CHECK_STATUS(mcl_program_generate(program, 1, MCL_GENERATE_DEFAULT, &result), MCL_ERROR_PROGRAM_HAS_ERRORS);
  CHECK(result == NULL);
  CHECK_ERROR_MENTIONS("error[MCL001]");
  CHECK_ERROR_MENTIONS("syntax_error.mcl:6:");
  size_t size = 1;
  CHECK_STATUS(mcl_program_generate_glb(program, 1, 0, NULL, 0, &size), MCL_ERROR_PROGRAM_HAS_ERRORS);
  CHECK(mcl_program_attribute_count(program) == 0);
  CHECK_STATUS(mcl_program_set_float(program, "length", 4), MCL_ERROR_PROGRAM_HAS_ERRORS);
  mcl_program_free(program);
}

/* A text without a path is taken to be program.mcl in the current folder. */
static void test_text_without_path(void) {
  const char* rules = "start Car;\nCar -> render(Nope);\n";
  mcl_program* program = NULL;
  CHECK_STATUS(mcl_program_load_text(rules, strlen(rules), NULL, NULL, &program), MCL_OK);
  if (!program) return;
  CHECK(mcl_program_may_generate(program) == 0);
  CHECK(mcl_program_diagnostic_count(program) >= 1);
  const mcl_diagnostic* first = mcl_program_diagnostic(program, 0);
  if (first) {
    const char* file = first->location.file;
    CHECK(file != NULL && strlen(file) > 12 && strcmp(file + strlen(file) - 12, "/program.mcl") == 0);
    CHECK(first->severity == MCL_SEVERITY_ERROR && first->location.begin_line == 2);
  }
  mcl_program_free(program);
}

static void test_warnings_do_not_block(void) {
  mcl_program* program = load_fixture(source("tests/capi/fixtures/unused.mcl"), 1);
  if (!program) return;
  mcl_result* result = NULL;
  CHECK_STATUS(mcl_program_generate(program, 0, 0, &result), MCL_OK);
  CHECK(mcl_result_mesh_count(result) == 1);
  mcl_result_free(result);
  mcl_program_free(program);
}

/* MCL 1.2: an enum attribute is MCL_TYPE_ENUM, its value the index of one of its values, and
 * mcl_program_set_text takes a value by name. */
static void test_enum_attribute(void) {
  mcl_program* program = NULL;
  CHECK_STATUS(mcl_program_load_file(source("tests/generator/fixtures/enums.mcl"), NULL, &program), MCL_OK);
  if (!program) return;
  CHECK(mcl_program_may_generate(program) == 1);
  const mcl_attribute* style = mcl_program_find_attribute(program, "style");
  CHECK(style != NULL && style->type == MCL_TYPE_ENUM && style->has_range);
  if (style) CHECK(style->min == 0 && style->max == 2 && style->default_value == 1);
  double value = -1;
  CHECK_STATUS(mcl_program_set_text(program, "style", "wagon"), MCL_OK);
  CHECK_STATUS(mcl_program_get_value(program, "style", &value), MCL_OK);
  CHECK(value == 2);
  CHECK_STATUS(mcl_program_set_text(program, "style", "wagn"), MCL_ERROR_ATTRIBUTE_TYPE);
  CHECK_STATUS(mcl_program_set_int(program, "style", 3), MCL_ERROR_OUT_OF_RANGE);
  mcl_result* result = NULL;
  CHECK_STATUS(mcl_program_generate(program, 0, 0, &result), MCL_OK);
  CHECK(mcl_result_mesh_count(result) == 1);  /* a wagon: one tyre, no extra */
  mcl_result_free(result);
  mcl_program_free(program);
}

static const mcl_attribute* attribute_named(const mcl_program* program, const char* name) {
  for (size_t i = 0; i < mcl_program_attribute_count(program); ++i)
    if (strcmp(mcl_program_attribute(program, i)->name, name) == 0) return mcl_program_attribute(program, i);
  return NULL;
}

static void test_attributes(mcl_program* program) {
  CHECK(mcl_program_attribute_count(program) > 8);
  const mcl_attribute* length = attribute_named(program, "length");
  CHECK(length != NULL);
  if (length) {
    CHECK(length->type == MCL_TYPE_FLOAT && length->origin == MCL_ORIGIN_DECLARED && length->has_range);
    CHECK(length->min == 3.95 && length->max == 4.75 && length->default_value == 4.0);
    CHECK(length->location.file != NULL && strstr(length->location.file, "hatchback.mcl") != NULL);
    CHECK(length->location.begin_line == 10);
    CHECK(length->enum_values == NULL && length->enum_value_count == 0);
  }
  const mcl_attribute* seats = mcl_program_find_attribute(program, "seats");
  CHECK(seats != NULL && seats->type == MCL_TYPE_INT && seats->default_value == 5);
  const mcl_attribute* spoiler = mcl_program_find_attribute(program, "has_spoiler");
  CHECK(spoiler != NULL && spoiler->type == MCL_TYPE_BOOL && spoiler->default_value == 0);
  const mcl_attribute* rims = mcl_program_find_attribute(program, "rim_style");
  CHECK(rims != NULL && rims->location.file != NULL && strstr(rims->location.file, "fittings.mcl") != NULL);
  if (rims) { /* an enum: its values by name, the value an index */
    CHECK(rims->type == MCL_TYPE_ENUM && rims->enum_value_count == 3 && rims->min == 0 && rims->max == 2);
    CHECK(rims->enum_value_count == 3 && strcmp(rims->enum_values[2], "sport") == 0 && rims->default_value == 1);
  }
  CHECK(mcl_program_attribute(program, mcl_program_attribute_count(program)) == NULL);
  CHECK(mcl_program_find_attribute(program, "lenght") == NULL);
  CHECK(mcl_last_status() == MCL_ERROR_UNKNOWN_ATTRIBUTE);
  CHECK_ERROR_MENTIONS("did you mean 'length'");
  CHECK(mcl_program_find_attribute(program, NULL) == NULL);
  CHECK(mcl_program_find_attribute(NULL, "length") == NULL);
  CHECK(mcl_last_status() == MCL_ERROR_INVALID_ARGUMENT);

  /* Setting values: the checks and messages of mcl-gen --set. */
  double value = 0;
  CHECK_STATUS(mcl_program_set_float(program, "length", 4.5), MCL_OK);
  CHECK_STATUS(mcl_program_get_value(program, "length", &value), MCL_OK);
  CHECK(value == 4.5);
  CHECK_STATUS(mcl_program_set_float(program, "length", 9), MCL_ERROR_OUT_OF_RANGE);
  CHECK_ERROR_MENTIONS("error[MCL201]: attribute 'length' = 9 is outside its range [3.95, 4.75]");
  CHECK_ERROR_MENTIONS("hatchback.mcl:10:");
  CHECK_STATUS(mcl_program_get_value(program, "length", &value), MCL_OK);
  CHECK(value == 4.5); /* the earlier value is kept */
  CHECK_STATUS(mcl_program_set_float(program, "lenght", 4.5), MCL_ERROR_UNKNOWN_ATTRIBUTE);
  CHECK_ERROR_MENTIONS("unknown attribute 'lenght'; did you mean 'length'?");
  CHECK_STATUS(mcl_program_set_float(program, "seats", 2.5), MCL_ERROR_ATTRIBUTE_TYPE);
  CHECK_ERROR_MENTIONS("must be a whole number (int)");
  CHECK_STATUS(mcl_program_set_int(program, "seats", 3), MCL_OK);
  CHECK_STATUS(mcl_program_set_int(program, "seats", 7), MCL_ERROR_OUT_OF_RANGE);
  CHECK_STATUS(mcl_program_set_bool(program, "length", 1), MCL_ERROR_ATTRIBUTE_TYPE);
  CHECK_ERROR_MENTIONS("mcl_program_set_float");
  CHECK_STATUS(mcl_program_set_float(program, "has_spoiler", 1), MCL_ERROR_ATTRIBUTE_TYPE);
  CHECK_ERROR_MENTIONS("mcl_program_set_bool");
  CHECK_STATUS(mcl_program_set_bool(program, "has_spoiler", 1), MCL_OK);
  CHECK_STATUS(mcl_program_set_float(program, "power", NAN), MCL_ERROR_ATTRIBUTE_TYPE);
  CHECK_ERROR_MENTIONS("not a finite number");
  CHECK_STATUS(mcl_program_set_text(program, "has_spoiler", "maybe"), MCL_ERROR_ATTRIBUTE_TYPE);
  CHECK_ERROR_MENTIONS("'maybe' is not a number, true or false");
  CHECK_STATUS(mcl_program_set_text(program, "has_spoiler", "2"), MCL_ERROR_ATTRIBUTE_TYPE);
  CHECK_ERROR_MENTIONS("must be true or false");
  CHECK_STATUS(mcl_program_set_text(program, "nope", "maybe"), MCL_ERROR_UNKNOWN_ATTRIBUTE);
  CHECK_STATUS(mcl_program_set_text(program, "has_spoiler", "false"), MCL_OK);
  CHECK_STATUS(mcl_program_get_value(program, "has_spoiler", &value), MCL_OK);
  CHECK(value == 0);
  CHECK_STATUS(mcl_program_set_text(program, "power", "0.75"), MCL_OK);
  CHECK_STATUS(mcl_program_set_text(NULL, "power", "1"), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_set_text(program, NULL, "1"), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_set_text(program, "power", NULL), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_set_float(NULL, "power", 1), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_set_float(program, NULL, 1), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_get_value(program, "power", NULL), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_set_colors(program, "#12345", NULL), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_ERROR_MENTIONS("#rrggbb");
  CHECK_STATUS(mcl_program_reset_values(program), MCL_OK);
  CHECK_STATUS(mcl_program_get_value(program, "length", &value), MCL_OK);
  CHECK(value == 4.0);
}

/* The .glb mcl-gen writes for `arguments`, or NULL. */
static unsigned char* mcl_gen_output(const char* arguments, size_t* size) {
  char output[512], command[2048];
  snprintf(output, sizeof output, "%s/mcl-gen.glb", temp_dir);
  snprintf(command, sizeof command, "'%s' '%s' %s -o '%s' 2>/dev/null", MCL_GEN_BINARY,
           source("examples/hatchback/hatchback.mcl"), arguments, output);
  if (system(command) != 0) {
    fprintf(stderr, "failed: %s\n", command);
    return NULL;
  }
  unsigned char* bytes = read_file(output, size);
  unlink(output);
  return bytes;
}

static void check_same_as_mcl_gen(const uint8_t* glb, size_t size, const char* arguments) {
  size_t expected_size = 0;
  unsigned char* expected = mcl_gen_output(arguments, &expected_size);
  CHECK(expected != NULL);
  if (!expected) return;
  CHECK(size == expected_size);
  if (size == expected_size && memcmp(glb, expected, size) != 0) {
    ++failures;
    fprintf(stderr, "the .glb differs from mcl-gen %s\n", arguments);
  }
  free(expected);
}

static void check_meshes(const mcl_result* result) {
  const size_t meshes = mcl_result_mesh_count(result);
  CHECK(meshes > 10);
  size_t triangles = 0;
  for (size_t m = 0; m < meshes; ++m) {
    const mcl_mesh* mesh = mcl_result_mesh(result, m);
    CHECK(mesh != NULL);
    if (!mesh) continue;
    CHECK(mesh->name != NULL && mesh->rule != NULL && mesh->name[0] && mesh->rule[0]);
    CHECK(mesh->node == mcl_result_container_count(result) + m);
    CHECK(mesh->vertex_count > 0 && mesh->positions && mesh->normals && mesh->colors);
    CHECK(mesh->index_count % 3 == 0 && mesh->indices != NULL);
    int in_range = 1;
    for (size_t i = 0; i < mesh->index_count; ++i) in_range &= mesh->indices[i] < mesh->vertex_count;
    CHECK(in_range);
    CHECK(mesh->transform[0] == 1 && mesh->transform[5] == 1 && mesh->transform[10] == 1 && mesh->transform[15] == 1);
    triangles += mesh->index_count / 3;
  }
  CHECK(triangles == mcl_result_triangle_count(result));
  CHECK(mcl_result_mesh(result, meshes) == NULL);
  CHECK(mcl_result_mesh(NULL, 0) == NULL);
}

static void test_generate(mcl_program* program) {
  /* Defaults and a seed: the same bytes as mcl-gen. */
  mcl_result* result = NULL;
  CHECK_STATUS(mcl_program_generate(program, 3, MCL_GENERATE_DEFAULT, &result), MCL_OK);
  if (!result) return;
  const uint8_t* glb = NULL;
  size_t size = 0;
  CHECK_STATUS(mcl_result_glb(result, &glb, &size), MCL_OK);
  CHECK(size > 1000 && memcmp(glb, "glTF", 4) == 0);
  check_same_as_mcl_gen(glb, size, "--seed 3");
  check_meshes(result);

  /* Caller-owned buffers: size query, too small, exact. */
  size_t needed = 0;
  CHECK_STATUS(mcl_result_copy_glb(result, NULL, 0, &needed), MCL_ERROR_BUFFER_TOO_SMALL);
  CHECK(needed == size);
  CHECK_ERROR_MENTIONS("bytes");
  unsigned char* buffer = malloc(needed);
  CHECK_STATUS(mcl_result_copy_glb(result, buffer, needed - 1, &needed), MCL_ERROR_BUFFER_TOO_SMALL);
  CHECK_STATUS(mcl_result_copy_glb(result, buffer, needed, &needed), MCL_OK);
  CHECK(memcmp(buffer, glb, size) == 0);
  CHECK_STATUS(mcl_result_copy_glb(result, buffer, needed, NULL), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_result_copy_glb(result, NULL, 10, &needed), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_result_glb(result, NULL, &size), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_result_glb(NULL, &glb, &size), MCL_ERROR_INVALID_ARGUMENT);
  free(buffer);
  mcl_result_free(result);

  /* Values, randomized draws and colours: mcl-gen --set … --randomize --primary. */
  CHECK_STATUS(mcl_program_set_float(program, "length", 4.5), MCL_OK);
  CHECK_STATUS(mcl_program_set_text(program, "has_spoiler", "true"), MCL_OK);
  CHECK_STATUS(mcl_program_set_colors(program, "#c81e1e", NULL), MCL_OK);
  needed = 0;
  CHECK_STATUS(mcl_program_generate_glb(program, 11, MCL_GENERATE_RANDOMIZE, NULL, 0, &needed),
               MCL_ERROR_BUFFER_TOO_SMALL);
  CHECK(needed > 1000);
  buffer = malloc(needed);
  CHECK_STATUS(mcl_program_generate_glb(program, 11, MCL_GENERATE_RANDOMIZE, buffer, needed, &size), MCL_OK);
  CHECK(size == needed);
  check_same_as_mcl_gen(buffer, size, "--seed 11 --randomize --set length=4.5 --set has_spoiler=true --primary '#c81e1e'");
  /* Another seed after the size query of the first: generated again, not the cached bytes. */
  size_t other = 0;
  unsigned char* second = malloc(needed * 2);
  CHECK_STATUS(mcl_program_generate_glb(program, 12, MCL_GENERATE_RANDOMIZE, second, needed * 2, &other), MCL_OK);
  CHECK(other != size || memcmp(second, buffer, size) != 0);
  free(second);
  free(buffer);
  CHECK_STATUS(mcl_program_generate_glb(program, 11, 0, NULL, 0, NULL), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_generate_glb(program, 11, 0, NULL, 5, &size), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_generate_glb(NULL, 11, 0, NULL, 0, &size), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_generate(program, 11, 1u << 20, &result), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_ERROR_MENTIONS("flags");
  CHECK_STATUS(mcl_program_generate(program, 11, 0, NULL), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_generate(NULL, 11, 0, &result), MCL_ERROR_INVALID_ARGUMENT);
  CHECK(result == NULL);

  /* A limit stops generation with the generator's code. */
  CHECK_STATUS(mcl_program_set_limits(program, 0, 0, 100), MCL_OK);
  CHECK_STATUS(mcl_program_generate(program, 11, 0, &result), MCL_ERROR_GENERATION);
  CHECK(result == NULL);
  CHECK_ERROR_MENTIONS("error[MCL204]");
  CHECK_STATUS(mcl_program_set_limits(program, 0, 0, 5000000), MCL_OK);
  CHECK_STATUS(mcl_program_set_limits(NULL, 0, 0, 1), MCL_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(mcl_program_generate(program, 11, 0, &result), MCL_OK);
  mcl_result_free(result);
  mcl_result_free(NULL);
  mcl_program_reset_values(program);
}

/* ---- the loader callback ---- */

typedef struct loader_state {
  int rules_asked, parts_asked, unknown_asked;
  unsigned char* part;
  size_t part_size;
} loader_state;

static mcl_read_result read_virtual(void* user_data, mcl_file_kind kind, const char* path, mcl_file_contents* contents) {
  loader_state* state = user_data;
  if (kind == MCL_FILE_RULES && strcmp(path, "/virtual/shared/size.mcl") == 0) {
    const char* text = "attr float size (1, 3, 2);\n";
    ++state->rules_asked;
    mcl_file_contents_set(contents, text, strlen(text));
    return MCL_READ_OK;
  }
  if (kind == MCL_FILE_PART && strcmp(path, "/virtual/parts/pipe.glb") == 0) {
    ++state->parts_asked;
    mcl_file_contents_set(contents, state->part, state->part_size);
    return MCL_READ_OK;
  }
  if (kind == MCL_FILE_PART && strstr(path, "/virtual/parts/exhaust") == path) return MCL_READ_FROM_DISK;
  ++state->unknown_asked;
  return MCL_READ_NOT_FOUND;
}

static void test_loader_callback(void) {
  loader_state state = {0, 0, 0, NULL, 0};
  state.part = read_file(source("examples/parts/exhaust.glb"), &state.part_size);
  CHECK(state.part != NULL);
  mcl_load_options options;
  mcl_load_options_init(&options);
  options.read = read_virtual;
  options.read_user_data = &state;
  const char* rules =
      "include \"shared/size.mcl\";\n"
      "model Pipe \"parts/pipe\";\n"
      "model Missing \"parts/missing\";\n"
      "start Car;\n"
      "Car -> container(size, 1, 1, Body);\n"
      "Body -> render(Pipe);\n";
  mcl_program* program = NULL;
  CHECK_STATUS(mcl_program_load_text(rules, strlen(rules), "/virtual/car.mcl", &options, &program), MCL_OK);
  CHECK(state.rules_asked >= 1 && state.parts_asked >= 1);
  /* The part the loader does not know is missing, as a missing file is (MCL010), in the root text. */
  int missing = 0;
  for (size_t i = 0; i < mcl_program_diagnostic_count(program); ++i) {
    const mcl_diagnostic* d = mcl_program_diagnostic(program, i);
    if (strcmp(d->code, "MCL010") == 0 && d->location.file && strcmp(d->location.file, "/virtual/car.mcl") == 0 &&
        d->location.begin_line == 3)
      missing = 1;
  }
  CHECK(missing);
  CHECK(mcl_program_may_generate(program) == 0);
  mcl_program_free(program);

  /* Without the missing model the program generates from the loader's bytes. */
  const char* complete =
      "include \"shared/size.mcl\";\n"
      "model Pipe \"parts/pipe\";\n"
      "start Car;\n"
      "Car -> container(size, 1, 1, Body);\n"
      "Body -> render(Pipe);\n";
  CHECK_STATUS(mcl_program_load_text(complete, strlen(complete), "/virtual/car.mcl", &options, &program), MCL_OK);
  CHECK(mcl_program_may_generate(program) == 1);
  CHECK(mcl_program_find_attribute(program, "size") != NULL);
  mcl_result* result = NULL;
  CHECK_STATUS(mcl_program_set_float(program, "size", 3), MCL_OK);
  CHECK_STATUS(mcl_program_generate(program, 0, 0, &result), MCL_OK);
  CHECK(mcl_result_mesh_count(result) == 1);
  if (mcl_result_mesh_count(result) == 1) CHECK(strcmp(mcl_result_mesh(result, 0)->name, "Pipe") == 0);
  mcl_result_free(result);
  mcl_program_free(program);

  /* A part the loader leaves to the disk is read from disk: here there is none. */
  const char* from_disk = "model Pipe \"parts/exhaust\";\nstart Car;\nCar -> render(Pipe);\n";
  CHECK_STATUS(mcl_program_load_text(from_disk, strlen(from_disk), "/virtual/car.mcl", &options, &program), MCL_OK);
  CHECK(mcl_program_may_generate(program) == 0);
  mcl_program_free(program);

  /* A root the loader does not have is not found. */
  CHECK_STATUS(mcl_program_load_file("/virtual/none.mcl", &options, &program), MCL_ERROR_NOT_FOUND);
  CHECK(mcl_file_contents_set(NULL, "x", 1) == MCL_ERROR_INVALID_ARGUMENT);
  free(state.part);
}

/* ---- distinct handles on two threads ---- */

typedef struct thread_job {
  uint64_t seed;
  unsigned char* glb;
  size_t size;
} thread_job;

static void* generate_on_thread(void* argument) {
  thread_job* job = argument;
  mcl_program* program = NULL;
  if (mcl_program_load_file(source("examples/hatchback/hatchback.mcl"), NULL, &program) != MCL_OK) return NULL;
  mcl_result* result = NULL;
  if (mcl_program_generate(program, job->seed, MCL_GENERATE_RANDOMIZE, &result) == MCL_OK) {
    const uint8_t* glb = NULL;
    mcl_result_glb(result, &glb, &job->size);
    job->glb = malloc(job->size);
    memcpy(job->glb, glb, job->size);
    mcl_result_free(result);
  }
  mcl_program_free(program);
  return NULL;
}

/* Both threads' vehicles equal those of a third program generated here afterwards. */
static void test_threads(void) {
  thread_job jobs[2] = {{21, NULL, 0}, {22, NULL, 0}};
  pthread_t threads[2];
  for (int t = 0; t < 2; ++t) pthread_create(&threads[t], NULL, generate_on_thread, &jobs[t]);
  for (int t = 0; t < 2; ++t) pthread_join(threads[t], NULL);
  mcl_program* program = NULL;
  CHECK_STATUS(mcl_program_load_file(source("examples/hatchback/hatchback.mcl"), NULL, &program), MCL_OK);
  for (int t = 0; t < 2; ++t) {
    mcl_result* result = NULL;
    CHECK(jobs[t].glb != NULL);
    CHECK_STATUS(mcl_program_generate(program, jobs[t].seed, MCL_GENERATE_RANDOMIZE, &result), MCL_OK);
    const uint8_t* glb = NULL;
    size_t size = 0;
    mcl_result_glb(result, &glb, &size);
    CHECK(jobs[t].glb && size == jobs[t].size && memcmp(glb, jobs[t].glb, size) == 0);
    mcl_result_free(result);
    free(jobs[t].glb);
  }
  mcl_program_free(program);
}

int main(void) {
  make_temp_dir();
  test_version();
  test_load_errors();
  test_syntax_error();
  test_text_without_path();
  test_warnings_do_not_block();
  test_enum_attribute();
  mcl_program* program = NULL;
  CHECK_STATUS(mcl_program_load_file(source("examples/hatchback/hatchback.mcl"), NULL, &program), MCL_OK);
  if (program) {
    CHECK(mcl_program_may_generate(program) == 1);
    CHECK(mcl_program_diagnostic_count(program) == 0);
    test_attributes(program);
    test_generate(program);
  }
  mcl_program_free(program);
  test_threads();
  mcl_program_free(NULL);
  test_loader_callback();
  CHECK(mcl_program_may_generate(NULL) == 0);
  CHECK(mcl_program_diagnostic_count(NULL) == 0);
  CHECK(mcl_last_status() == MCL_ERROR_INVALID_ARGUMENT);
  remove_temp_dir();
  printf("capi_test: %d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
