// The test runner: Catch2's session inside one PETSc session (the Newton tests use SNES).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "core/parallel/petsc_session.hpp"

int main(int argc, char** argv) {
  const meshfree::PetscSession petsc({});
  return Catch::Session().run(argc, argv);
}
