// The C++ libraries and the C API in one program (docs/embedding.md, "C and C++ in one
// program"): both generate the same vehicle, byte for byte, and the program exits cleanly.
#include <cstdio>
#include <cstring>

#include "cpp_vehicle.h"
#include "mcl/mcl.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const CppVehicle vehicle = generateThroughCpp(argv[1]);
  mcl_program* embedded = nullptr;
  if (!vehicle.generated || mcl_program_load_file(argv[1], nullptr, &embedded) != MCL_OK) return 1;
  mcl_result* result = nullptr;
  const bool generated = mcl_program_generate(embedded, 5, MCL_GENERATE_RANDOMIZE, &result) == MCL_OK;
  const uint8_t* bytes = nullptr;
  std::size_t size = 0;
  if (generated) mcl_result_glb(result, &bytes, &size);
  const bool same = generated && size == vehicle.glb.size() && std::memcmp(bytes, vehicle.glb.data(), size) == 0;
  mcl_result_free(result);
  mcl_program_free(embedded);
  if (!same) {
    std::fprintf(stderr, "the C API and the C++ libraries disagree\n");
    return 1;
  }
  return 0;
}
