// main() of the TRIBO-SPH tests: MPI around GoogleTest, output from rank 0 only.

#include "test_runner.h"

int main(int argc, char **argv)
{
  return run_tests_with_mpi(argc, argv);
}
