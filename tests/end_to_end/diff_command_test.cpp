// `fracture diff` stands in for OpenImageIO's idiff: the same exit code on the same
// pairs and thresholds, spelled as idiff spells them. Runs the real idiff when it is
// installed (Debian's openimageio-tools); skips, saying so, when it is not.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/run/subprocess.hpp"
#include "render/png_io.hpp"
#include "support/run_fracture.hpp"

namespace fs = std::filesystem;
using fracture::render::Rgb8Image;

namespace {

// A 10x10 grey picture with `count` pixels (from the first) changed by `codes` in red.
Rgb8Image changed(int count, int codes, int width = 10) {
  Rgb8Image image(width, 10, uint8_t(100));
  for (int i = 0; i < count && i < width * 10; ++i) image.pixel(i % width, i / width)[0] = uint8_t(100 + codes);
  return image;
}

struct Pair {
  std::string name;
  Rgb8Image b;  // compared with the grey reference (unless `file` says otherwise)
  std::string file = "";  // "missing" or "junk": B is no PNG
};

}  // namespace

TEST(DiffCommand, ExitCodesMatchIdiffOnPairsAndThresholds) {
  if (!fracture::app::findProgram("idiff"))
    GTEST_SKIP() << "idiff is not installed (apt-get install openimageio-tools): agreement not checked";
  const fs::path dir = fs::temp_directory_path() / ("fracture_idiff_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path reference = dir / "ref.png";
  fracture::render::writePng(reference.string(), changed(0, 0));
  const std::vector<Pair> pairs = {
      {"equal", changed(0, 0)},         {"one_by_2", changed(1, 2)},      {"tenth_by_10", changed(10, 10)},
      {"all_by_155", changed(100, 155)}, {"one_by_40", changed(1, 40)},    {"half_by_1", changed(50, 1)},
      {"three_by_5", changed(3, 5)},     {"wider", changed(0, 0, 11)},
      {"missing", {}, "missing"},        {"junk", {}, "junk"}};
  const std::vector<std::vector<std::string>> thresholds = {
      {},
      {"-fail", "0.05", "-failpercent", "5", "-warn", "0.01", "-warnpercent", "1"},
      {"-fail", "0.02", "-hardfail", "0.1", "-warn", "0.003"},
      {"-fail", "0.005", "-failpercent", "30", "-hardwarn", "0.05"},
      {"-fail", "0.001", "-allowfailures", "3"}};
  int compared = 0;
  for (const Pair& p : pairs) {
    const fs::path b = dir / (p.name + ".png");
    if (p.file == "junk") std::ofstream(b) << "not a png";
    else if (p.file.empty()) fracture::render::writePng(b.string(), p.b);
    for (const auto& t : thresholds) {
      std::vector<std::string> idiff = {"idiff", "-q"};
      idiff.insert(idiff.end(), t.begin(), t.end());
      idiff.insert(idiff.end(), {reference.string(), b.string()});
      std::vector<std::string> ours = {"diff", reference.string(), b.string()};
      ours.insert(ours.end(), t.begin(), t.end());
      const int expected = fracture::app::runProgram(idiff).exitCode;
      const auto got = fracture::test::runFracture(ours);
      std::string flags;
      for (const auto& f : t) flags += f + " ";
      EXPECT_EQ(got.exitCode, expected) << p.name << " with " << flags << "\n" << got.output;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 50);  // 10 pairs, 5 threshold sets
  EXPECT_FALSE(fs::exists(fs::current_path() / "diff")) << "a picture was written although none was asked for";
  fs::remove_all(dir);
}

TEST(DiffCommand, ThresholdsAreValidated) {
  const std::string a = std::string(FRACTURE_SOURCE_DIR) + "/tests/golden/box_embree.png";
  for (const std::vector<std::string> bad :
       {std::vector<std::string>{"-fail", "-1"}, {"--failpercent", "101"}, {"-warn", "nan"}, {"-hardfail", "-0.5"},
        {"-failpercent", "nan"}, {"-fail", "x"}}) {
    std::vector<std::string> args = {"diff", a, a};
    args.insert(args.end(), bad.begin(), bad.end());
    const auto r = fracture::test::runFracture(args);
    EXPECT_EQ(r.exitCode, 2) << bad[0] << " " << bad[1] << "\n" << r.output;
  }
}

TEST(DiffCommand, DifferencePictureOnlyWhereAsked) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_diffpic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fracture::render::writePng((dir / "a.png").string(), changed(0, 0));
  fracture::render::writePng((dir / "b.png").string(), changed(5, 50));
  const auto r = fracture::test::runFracture(
      std::vector<std::string>{"diff", (dir / "a.png").string(), (dir / "b.png").string(), "-o", (dir / "d.png").string()});
  EXPECT_EQ(r.exitCode, 2) << r.output;  // five pixels over the default 1e-6: failure
  EXPECT_TRUE(fs::exists(dir / "d.png"));
  fs::remove_all(dir);
}
