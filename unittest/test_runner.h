// MPI around GoogleTest, output from rank 0 only; shared by test_main.cpp and the tests that
// parse arguments of their own.

#ifndef TRIBO_TEST_RUNNER_H
#define TRIBO_TEST_RUNNER_H

#include "gtest/gtest.h"

#include <functional>
#include <mpi.h>

// parse() sees the arguments GoogleTest left; returns false to stop (with exit code 1)
inline int run_tests_with_mpi(int argc, char **argv,
                              const std::function<bool(int, char **, int)> &parse = nullptr)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (parse && !parse(argc, argv, me)) {
    MPI_Finalize();
    return 1;
  }
  if (me != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int rv = RUN_ALL_TESTS();
  int all;
  MPI_Allreduce(&rv, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return all;
}

#endif
