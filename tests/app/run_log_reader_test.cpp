// The run log's frame lines read back: times and obstacle poses to the bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/run/run_log_reader.hpp"
#include "sim/error.hpp"

namespace fs = std::filesystem;

TEST(RunLogReader, ReadsTimesAndObstaclePosesBackExactly) {
  const fs::path path = fs::temp_directory_path() / ("fracture_log_" + std::to_string(::getpid()) + ".jsonl");
  // Lines as RunLog writes them (app/run/run_log.cpp), with awkward doubles.
  const double t = 0.1 + 0.2, x = 1.0 / 3.0, y = -2.5e-17;
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.3, -0.1, 0.7, 0.2).normalized();
  using fracture::app::jsonNumber;
  std::ofstream(path) << "{\"scene\":\"s\",\"bodies\":[]}\n"
                      << "{\"frame\":0,\"time\":0,\"steps\":0,\"fragments\":1,\"fragment_volumes\":[0.001]}\n"
                      << "{\"frame\":1,\"time\":" << jsonNumber(t) << ",\"obstacles\":[{\"name\":\"ball\",\"position\":["
                      << jsonNumber(x) << "," << jsonNumber(y) << ",2],\"orientation\":[" << jsonNumber(q.w()) << ","
                      << jsonNumber(q.x()) << "," << jsonNumber(q.y()) << "," << jsonNumber(q.z()) << "]}]}\n"
                      << "{\"stopped\":\"interrupted\",\"exit_code\":130}\n";
  const auto frames = fracture::app::readLoggedFrames(path.string());
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].frame, 0);
  EXPECT_TRUE(frames[0].obstacles.empty());
  EXPECT_EQ(frames[1].frame, 1);
  EXPECT_EQ(frames[1].time, t);  // exact: 17 digits read back
  ASSERT_EQ(frames[1].obstacles.size(), 1u);
  EXPECT_EQ(frames[1].obstacles[0].name, "ball");
  EXPECT_EQ(frames[1].obstacles[0].position.x(), x);
  EXPECT_EQ(frames[1].obstacles[0].position.y(), y);
  EXPECT_EQ(frames[1].obstacles[0].orientation.coeffs(), q.coeffs());
  // A frame line without its time names the file and line.
  std::ofstream(path) << "{\"scene\":\"s\"}\n{\"frame\":0,\"steps\":0}\n";
  try {
    fracture::app::readLoggedFrames(path.string());
    ADD_FAILURE() << "no error";
  } catch (const fracture::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":2: a frame line without its time"), std::string::npos)
        << e.what();
  }
  fs::remove(path);
}
