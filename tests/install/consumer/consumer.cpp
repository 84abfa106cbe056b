// Generates one vehicle through the installed C++ libraries (MCL::engine) and prints what it is.
#include <cstdio>

#include "cpp_vehicle.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const CppVehicle vehicle = generateThroughCpp(argv[1]);
  if (!vehicle.generated) return 1;
  std::printf("seed 5: %zu parts, %zu triangles, %zu bytes of .glb\n", vehicle.parts, vehicle.triangles,
              vehicle.glb.size());
  return 0;
}
