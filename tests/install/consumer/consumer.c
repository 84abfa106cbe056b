/* Generates one vehicle through the installed C API (MCL::c) and prints what it is. */
#include <stdio.h>

#include "mcl/mcl.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  if (mcl_version() / 10000 != MCL_VERSION_MAJOR) return 3;
  mcl_program* program = NULL;
  if (mcl_program_load_file(argv[1], NULL, &program) != MCL_OK) {
    fprintf(stderr, "%s\n", mcl_last_error());
    return 1;
  }
  mcl_result* result = NULL;
  if (mcl_program_generate(program, 5, MCL_GENERATE_RANDOMIZE, &result) != MCL_OK) {
    fprintf(stderr, "%s\n", mcl_last_error());
    mcl_program_free(program);
    return 1;
  }
  const uint8_t* glb = NULL;
  size_t size = 0;
  mcl_result_glb(result, &glb, &size);
  printf("seed 5: %zu parts, %zu triangles, %zu bytes of .glb\n", mcl_result_mesh_count(result),
         mcl_result_triangle_count(result), size);
  mcl_result_free(result);
  mcl_program_free(program);
  return 0;
}
