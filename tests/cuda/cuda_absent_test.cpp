// Without a CUDA device (CI, and the development machine) the CUDA build still behaves: cudaAvailable() answers false
// without crashing, and asking for the CUDA backend is a one-line error with a non-zero exit. Skips where a device is
// present (the gpu tests cover that case).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_support.h"

#include "settle/cuda_backend.h"
#include "settle/error.h"
#include "settle/io/mesh_io.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle {
namespace {

namespace fs = std::filesystem;

#define REQUIRE_NO_CUDA()                                                                         \
  do {                                                                                            \
    if (cudaAvailable()) GTEST_SKIP() << "a CUDA device is present: the no-device paths are not reachable"; \
  } while (0)

using test::CliOutcome;
using test::runSettle;
using Outcome = CliOutcome;

TEST(CudaAbsent, AvailableIsFalseAndBackendRefuses) {
  REQUIRE_NO_CUDA();
  EXPECT_FALSE(cudaAvailable());  // again: a second call must not crash either
  try {
    (void)makeCudaBackend();
    ADD_FAILURE() << "makeCudaBackend succeeded without a device";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cuda: no CUDA device found (", 0), 0u) << e.what();
  }
  EXPECT_THROW(cudaDeviceName(), Error);
}

class CudaAbsentCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::freshTempDir("settle_cuda_absent");
    cube_ = (dir_ / "cube.obj").string();
    plane_ = (dir_ / "plane.obj").string();
    saveMesh(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.1}), cube_);
    saveMesh(makePlane(1.0), plane_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string cube_, plane_;
};

TEST_F(CudaAbsentCli, BackendCudaIsAOneLineError) {
  REQUIRE_NO_CUDA();
  for (const std::string args : {"query translate --backend cuda --moving " + cube_ + " --fixed " + plane_ +
                                     " --moving-pose 1,0,0,0,0,1,0,0,0,0,1,0.3,0,0,0,1",
                                 "place --backend cuda --object " + cube_ + " --area " + plane_}) {
    const Outcome r = runSettle(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_NE(r.err.find("settle: error: --backend cuda: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no CUDA device found"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_TRUE(r.out.empty() || r.out.find("placements") == std::string::npos) << r.out;
  }
  // auto falls back to the CPU
  const Outcome a = runSettle("query translate --backend auto --moving " + cube_ + " --fixed " + plane_ +
                              " --moving-pose 1,0,0,0,0,1,0,0,0,0,1,0.3,0,0,0,1");
  EXPECT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("\"backend\": \"cpu\""), std::string::npos) << a.out;
}

}  // namespace
}  // namespace settle
