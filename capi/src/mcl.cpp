// The C API's entry points (mcl.h): argument checks, the thread's last error, and the one
// catch-all that keeps every C++ exception inside the library.
#include "mcl/mcl.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "embedded_program.h"

using mcl::capi::Failure;

namespace {

thread_local mcl_status tLastStatus = MCL_OK;
thread_local std::string tLastError;

void setLastError(mcl_status status, const char* message) noexcept {
  tLastStatus = status;
  try {
    tLastError = message;
  } catch (...) {  // no memory for the message: the status alone still tells
    tLastError.clear();
  }
}

mcl_status failWith(const Failure& failure) noexcept {
  setLastError(failure.status, failure.message.c_str());
  return failure.status;
}

mcl_status invalid(const char* message) noexcept {
  setLastError(MCL_ERROR_INVALID_ARGUMENT, message);
  return MCL_ERROR_INVALID_ARGUMENT;
}

std::nullptr_t invalidPointer(const char* message) noexcept {
  invalid(message);
  return nullptr;
}

// Runs `body` (returning an mcl_status) with the last error cleared first and every exception
// turned into a status.
template <class Body>
mcl_status guarded(Body&& body) noexcept {
  try {
    tLastStatus = MCL_OK;
    tLastError.clear();
    return body();
  } catch (const std::bad_alloc&) {
    setLastError(MCL_ERROR_OUT_OF_MEMORY, "out of memory");
    return MCL_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    setLastError(MCL_ERROR_INTERNAL, (std::string("internal error: ") + e.what()).c_str());
    return MCL_ERROR_INTERNAL;
  } catch (...) {
    setLastError(MCL_ERROR_INTERNAL, "internal error: an unknown exception");
    return MCL_ERROR_INTERNAL;
  }
}

// The same for functions that hand out a pointer: null on any failure.
template <class T, class Body>
T* guardedPointer(Body&& body) noexcept {
  T* out = nullptr;
  guarded([&] {
    out = body();
    return tLastStatus;
  });
  return out;
}

mcl_status checkIndex(std::size_t index, std::size_t count, const char* what) noexcept {
  if (index < count) return MCL_OK;
  setLastError(MCL_ERROR_INVALID_ARGUMENT,
               (std::string(what) + " index " + std::to_string(index) + " is out of range (there are " +
                std::to_string(count) + ")")
                   .c_str());
  return MCL_ERROR_INVALID_ARGUMENT;
}

// What `read` gives of `*handle`, or a zero value (INVALID_ARGUMENT) when `handle` is NULL.
template <class Handle, class Read>
auto fromHandle(const Handle* handle, const char* nullMessage, Read&& read) noexcept {
  decltype(read(*handle)) value{};
  guarded([&] {
    if (!handle) return invalid(nullMessage);
    value = read(*handle);
    return MCL_OK;
  });
  return value;
}

// Element `index` of what `items` gives of `*handle`, or NULL (INVALID_ARGUMENT) for a NULL
// handle or an index past the end.
template <class Item, class Handle, class Items>
const Item* elementOf(const Handle* handle, const char* nullMessage, std::size_t index, const char* what,
                      Items&& items) noexcept {
  return guardedPointer<const Item>([&]() -> const Item* {
    if (!handle) return invalidPointer(nullMessage);
    const auto& all = items(*handle);
    if (checkIndex(index, all.size(), what) != MCL_OK) return nullptr;
    return &all[index];
  });
}

mcl_status load(mcl::capi::LoadRequest& request, const mcl_load_options* given, mcl_program** program) {
  mcl_load_options options;
  mcl_load_options_init(&options);
  if (given) {
    if (given->struct_size < offsetof(mcl_load_options, read))
      return invalid("mcl_load_options.struct_size is not set (call mcl_load_options_init)");
    // Fields past the caller's struct_size keep their defaults (an older header).
    std::memcpy(&options, given, std::min(given->struct_size, sizeof options));
  }
  if (options.allowed_root_count && !options.allowed_roots) return invalid("allowed_roots is NULL");
  for (std::size_t i = 0; i < options.allowed_root_count; ++i) {
    if (!options.allowed_roots[i]) return invalid("an allowed root is NULL");
    request.allowedRoots.emplace_back(options.allowed_roots[i]);
  }
  request.read = options.read;
  request.readUserData = options.read_user_data;
  request.readConfiguration = options.read_configuration != 0;
  Failure failure;
  auto loaded = mcl_program::load(request, failure);
  if (!loaded) return failWith(failure);
  *program = loaded.release();
  return MCL_OK;
}

mcl_status setValue(mcl_program* program, const char* name, double value, mcl_program::ValueKind kind) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    if (!name) return invalid("name is NULL");
    Failure failure;
    return program->setValue(name, value, kind, failure) ? MCL_OK : failWith(failure);
  });
}

mcl_status copyOut(const std::string& bytes, void* buffer, size_t capacity, size_t* size) {
  *size = bytes.size();
  if (bytes.size() > capacity) {
    setLastError(MCL_ERROR_BUFFER_TOO_SMALL, ("the .glb needs " + std::to_string(bytes.size()) +
                                              " bytes; the buffer holds " + std::to_string(capacity))
                                                 .c_str());
    return MCL_ERROR_BUFFER_TOO_SMALL;
  }
  if (!bytes.empty()) std::memcpy(buffer, bytes.data(), bytes.size());
  return MCL_OK;
}

}  // namespace

extern "C" {

uint32_t mcl_version(void) { return MCL_VERSION_NUMBER; }
const char* mcl_version_string(void) { return MCL_VERSION_STRING; }

const char* mcl_status_name(mcl_status status) {
  switch (status) {
    case MCL_OK: return "MCL_OK";
    case MCL_ERROR_INVALID_ARGUMENT: return "MCL_ERROR_INVALID_ARGUMENT";
    case MCL_ERROR_NOT_FOUND: return "MCL_ERROR_NOT_FOUND";
    case MCL_ERROR_CONFIGURATION: return "MCL_ERROR_CONFIGURATION";
    case MCL_ERROR_PROGRAM_HAS_ERRORS: return "MCL_ERROR_PROGRAM_HAS_ERRORS";
    case MCL_ERROR_UNKNOWN_ATTRIBUTE: return "MCL_ERROR_UNKNOWN_ATTRIBUTE";
    case MCL_ERROR_ATTRIBUTE_TYPE: return "MCL_ERROR_ATTRIBUTE_TYPE";
    case MCL_ERROR_OUT_OF_RANGE: return "MCL_ERROR_OUT_OF_RANGE";
    case MCL_ERROR_GENERATION: return "MCL_ERROR_GENERATION";
    case MCL_ERROR_BUFFER_TOO_SMALL: return "MCL_ERROR_BUFFER_TOO_SMALL";
    case MCL_ERROR_OUT_OF_MEMORY: return "MCL_ERROR_OUT_OF_MEMORY";
    case MCL_ERROR_INTERNAL: return "MCL_ERROR_INTERNAL";
    case MCL_STATUS_FORCE_32BIT: break;
  }
  return "MCL_ERROR_UNKNOWN";
}

mcl_status mcl_last_status(void) { return tLastStatus; }
const char* mcl_last_error(void) { return tLastError.c_str(); }

mcl_status mcl_file_contents_set(mcl_file_contents* contents, const void* data, size_t size) {
  return guarded([&] {
    if (!contents) return invalid("contents is NULL");
    if (!data && size) return invalid("data is NULL");
    contents->bytes.assign(static_cast<const char*>(data), size);
    return MCL_OK;
  });
}

void mcl_load_options_init(mcl_load_options* options) {
  if (!options) return;
  std::memset(options, 0, sizeof *options);
  options->struct_size = sizeof *options;
  options->read_configuration = 1;
}

mcl_status mcl_program_load_file(const char* path, const mcl_load_options* options, mcl_program** program) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    *program = nullptr;
    if (!path) return invalid("path is NULL");
    if (!*path) return invalid("path is empty");
    mcl::capi::LoadRequest request;
    request.path = path;
    return load(request, options, program);
  });
}

mcl_status mcl_program_load_text(const char* text, size_t size, const char* path, const mcl_load_options* options,
                                 mcl_program** program) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    *program = nullptr;
    if (!text && size) return invalid("text is NULL");
    if (path && !*path) return invalid("path is empty");
    mcl::capi::LoadRequest request;
    request.path = path ? path : "program.mcl";
    request.text = std::string(text ? text : "", size);
    return load(request, options, program);
  });
}

void mcl_program_free(mcl_program* program) {
  guarded([&] {
    delete program;
    return MCL_OK;
  });
}

int mcl_program_may_generate(const mcl_program* program) {
  return fromHandle(program, "program is NULL", [](const mcl_program& p) { return p.mayGenerate() ? 1 : 0; });
}

size_t mcl_program_diagnostic_count(const mcl_program* program) {
  return fromHandle(program, "program is NULL", [](const mcl_program& p) { return p.diagnostics().size(); });
}

const mcl_diagnostic* mcl_program_diagnostic(const mcl_program* program, size_t index) {
  return elementOf<mcl_diagnostic>(program, "program is NULL", index, "diagnostic",
                                   [](const mcl_program& p) -> const auto& { return p.diagnostics(); });
}

size_t mcl_program_attribute_count(const mcl_program* program) {
  return fromHandle(program, "program is NULL", [](const mcl_program& p) { return p.attributes().size(); });
}

const mcl_attribute* mcl_program_attribute(const mcl_program* program, size_t index) {
  return elementOf<mcl_attribute>(program, "program is NULL", index, "attribute",
                                  [](const mcl_program& p) -> const auto& { return p.attributes(); });
}

const mcl_attribute* mcl_program_find_attribute(const mcl_program* program, const char* name) {
  return guardedPointer<const mcl_attribute>([&]() -> const mcl_attribute* {
    if (!program) return invalidPointer("program is NULL");
    if (!name) return invalidPointer("name is NULL");
    Failure failure;
    const mcl_attribute* found = program->findAttribute(name, failure);
    if (!found) failWith(failure);
    return found;
  });
}

mcl_status mcl_program_set_float(mcl_program* program, const char* name, double value) {
  return setValue(program, name, value, mcl_program::ValueKind::Number);
}

mcl_status mcl_program_set_int(mcl_program* program, const char* name, int64_t value) {
  return setValue(program, name, static_cast<double>(value), mcl_program::ValueKind::Number);
}

mcl_status mcl_program_set_bool(mcl_program* program, const char* name, int value) {
  // Any C truth value: the check that a bool is 0 or 1 concerns numbers and text.
  return setValue(program, name, value != 0 ? 1.0 : 0.0, mcl_program::ValueKind::Bool);
}

mcl_status mcl_program_set_text(mcl_program* program, const char* name, const char* value) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    if (!name) return invalid("name is NULL");
    if (!value) return invalid("value is NULL");
    Failure failure;
    return program->setText(name, value, failure) ? MCL_OK : failWith(failure);
  });
}

mcl_status mcl_program_get_value(const mcl_program* program, const char* name, double* value) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    if (!name) return invalid("name is NULL");
    if (!value) return invalid("value is NULL");
    Failure failure;
    return program->value(name, *value, failure) ? MCL_OK : failWith(failure);
  });
}

mcl_status mcl_program_reset_values(mcl_program* program) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    program->resetValues();
    return MCL_OK;
  });
}

mcl_status mcl_program_set_colors(mcl_program* program, const char* primary, const char* secondary) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    Failure failure;
    return program->setColors(primary, secondary, failure) ? MCL_OK : failWith(failure);
  });
}

mcl_status mcl_program_set_limits(mcl_program* program, uint32_t max_depth, uint32_t max_containers,
                                  uint64_t max_triangles) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    program->setLimits(max_depth, max_containers, max_triangles);
    return MCL_OK;
  });
}

mcl_status mcl_program_generate(mcl_program* program, uint64_t seed, uint32_t flags, mcl_result** result) {
  return guarded([&] {
    if (!result) return invalid("result is NULL");
    *result = nullptr;
    if (!program) return invalid("program is NULL");
    auto generated = std::make_unique<mcl_result>();
    Failure failure;
    if (!program->generate(seed, flags, *generated, failure)) return failWith(failure);
    *result = generated.release();
    return MCL_OK;
  });
}

mcl_status mcl_program_generate_glb(mcl_program* program, uint64_t seed, uint32_t flags, void* buffer,
                                    size_t capacity, size_t* size) {
  return guarded([&] {
    if (!program) return invalid("program is NULL");
    if (!size) return invalid("size is NULL");
    if (!buffer && capacity) return invalid("buffer is NULL but capacity is not 0");
    Failure failure;
    const std::string* glb = program->generateGlb(seed, flags, failure);
    if (!glb) return failWith(failure);
    return copyOut(*glb, buffer, capacity, size);
  });
}

void mcl_result_free(mcl_result* result) {
  guarded([&] {
    delete result;
    return MCL_OK;
  });
}

mcl_status mcl_result_glb(const mcl_result* result, const uint8_t** data, size_t* size) {
  return guarded([&] {
    if (!result) return invalid("result is NULL");
    if (!data || !size) return invalid("data or size is NULL");
    *data = reinterpret_cast<const uint8_t*>(result->glb.data());
    *size = result->glb.size();
    return MCL_OK;
  });
}

mcl_status mcl_result_copy_glb(const mcl_result* result, void* buffer, size_t capacity, size_t* size) {
  return guarded([&] {
    if (!result) return invalid("result is NULL");
    if (!size) return invalid("size is NULL");
    if (!buffer && capacity) return invalid("buffer is NULL but capacity is not 0");
    return copyOut(result->glb, buffer, capacity, size);
  });
}

size_t mcl_result_mesh_count(const mcl_result* result) {
  return fromHandle(result, "result is NULL", [](const mcl_result& r) { return r.meshes.size(); });
}

const mcl_mesh* mcl_result_mesh(const mcl_result* result, size_t index) {
  return elementOf<mcl_mesh>(result, "result is NULL", index, "mesh",
                             [](const mcl_result& r) -> const auto& { return r.meshes; });
}

size_t mcl_result_triangle_count(const mcl_result* result) {
  return fromHandle(result, "result is NULL", [](const mcl_result& r) { return r.triangles; });
}

size_t mcl_result_container_count(const mcl_result* result) {
  return fromHandle(result, "result is NULL", [](const mcl_result& r) { return r.scene.nodes.size(); });
}

}  // extern "C"
