// The exit-status contract of every tool (README "Exit status"): 0 success, 2 for every bad
// input with one line on stderr naming the flag or the file and JSON path, the value and what
// is allowed, 1 only for an internal failure; no library text; nothing written under an output
// name by a failed run. Each case below is one the tools got wrong before (issue 13: exit 1 with
// library text, exit 0 with NaN pixels, silently accepted or wrapped values, destroyed devices
// and symlinks, outputs found unwritable after the work). SKY_RENDER_EXE, SKY_REF_EXE,
// SKY_DEMO_EXE and SKY_BENCH_EXE in the environment run the same cases against other builds.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "process.h"
#include "sky/image.h"

namespace {

namespace fs = std::filesystem;
using sky::test::RunResult;

std::string tool(const std::string& name) {
  if (name == "sky-render") return sky::test::toolPath("SKY_RENDER_EXE", SKY_RENDER_EXE_PATH);
  if (name == "sky-ref") return sky::test::toolPath("SKY_REF_EXE", SKY_REF_EXE_PATH);
  if (name == "sky-demo") return sky::test::toolPath("SKY_DEMO_EXE", SKY_DEMO_EXE_PATH);
  return sky::test::toolPath("SKY_BENCH_EXE", SKY_BENCH_EXE_PATH);
}

// One case: the tool, its arguments ({dir} is the case's directory, {src} the source tree), the
// files it is given, the exit status and the text its one-line message must contain.
struct Case {
  std::string name, tool;
  std::vector<std::string> args;
  int exit_code;
  std::string message;  // must appear in stderr (exit 2), "" for exit 0
  std::vector<std::pair<std::string, std::string>> files = {};  // name -> content, made in {dir}
  double max_seconds = 30;
};

std::string expand(std::string s, const std::string& dir) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{dir}", dir}, {"{src}", SKY_SOURCE_DIR}}) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) s.replace(at, key.size(), value);
  }
  return s;
}

const std::string kAtm = R"({ "name": "t", "bottom_radius_m": 6360e3, "top_radius_m": 6420e3, "solar_irradiance": 1.5,
  "components": [ { "name": "air", "sigma_s": 1e-5, "density": { "type": "exponential", "scale_height_m": 8000 },
                    "phase": { "type": "rayleigh" } } ] })";

std::string atm(const std::string& what, const std::string& with) {
  std::string s = kAtm;
  return s.replace(s.find(what), what.size(), with);
}

const std::vector<std::string> kSmall = {"--width", "16", "--height", "8", "--quality", "low"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<std::string> kSlab = {"slab", "--tau", "1", "--albedo", "0.9", "--phase", "iso", "--mu0", "1",
                                        "--samples", "1000"};

std::vector<Case> cases() {
  return {
      // Exit 1 with library text before.
      {"AtmosphereWrongType", "sky-render", with({"--atmosphere", "{dir}/a.json", "--out", "{dir}/x.exr"}, kSmall), 2,
       "sky-render: {dir}/a.json: name must be a string (got 5)", {{"a.json", atm(R"("name": "t")", R"("name": 5)")}}},
      {"RefAtmosphereWrongType", "sky-ref",
       {"radiance", "--atmosphere", "{dir}/a.json", "--sun-zenith", "10", "--view-zenith", "0", "--orders", "1"}, 2,
       "sky-ref radiance: {dir}/a.json: name must be a string (got 5)", {{"a.json", atm(R"("name": "t")", R"("name": 5)")}}},
      {"SceneNumberBeyondDouble", "sky-render", {"--scene", "{dir}/s.json", "--out", "{dir}/x.exr"}, 2,
       "sky-render: {dir}/s.json: sun.zenith_deg: the number 1e999 is beyond the range of a double",
       {{"s.json", R"({"sun": {"zenith_deg": 1e999}})"}}},
      {"RefImageSceneNumberBeyondDouble", "sky-ref", {"image", "--scene", "{dir}/s.json", "--out", "{dir}/x.exr"}, 2,
       "sky-ref image: {dir}/s.json: clouds.coverage: the number 1e999 is beyond the range of a double",
       {{"s.json", R"({"clouds": {"enabled": true, "coverage": 1e999}})"}}},
      {"SceneIsADirectory", "sky-render", {"--scene", "{dir}", "--out", "{dir}/x.exr"}, 2,
       "sky-render: --scene {dir}: is a directory, not a file"},
      {"RefImageSceneIsADirectory", "sky-ref", {"image", "--scene", "{dir}", "--out", "{dir}/x.exr"}, 2,
       "sky-ref image: --scene {dir}: is a directory, not a file"},
      {"OutInProc", "sky-render", with({"--out", "/proc/x.exr"}, kSmall), 2,
       "sky-render: --out /proc/x.exr: cannot create a file in /proc (No such file or directory)"},
      {"StatsInMissingFolder", "sky-render", with({"--out", "{dir}/x.exr", "--stats", "{dir}/no/s.json"}, kSmall), 2,
       "sky-render: --stats {dir}/no/s.json: directory {dir}/no does not exist"},
      {"RefLutOutInProc", "sky-ref", {"lut", "transmittance", "--out", "/proc/x.exr"}, 2,
       "sky-ref lut: --out /proc/x.exr: cannot create a file in /proc (No such file or directory)"},
      {"RefImageOutInMissingFolder", "sky-ref",
       {"image", "--scene", "{src}/demo/scenes/clouds.json", "--out", "{dir}/no/x.exr"}, 2,
       "sky-ref image: --out {dir}/no/x.exr: directory {dir}/no does not exist"},
      {"RefSlabOutInProc", "sky-ref", with(kSlab, {"--out", "/proc/x.csv"}), 2,
       "sky-ref slab: --out /proc/x.csv: cannot create a file in /proc (No such file or directory)"},
      {"OutIsADirectory", "sky-render", with({"--out", "{dir}/d.exr"}, kSmall), 2,
       "sky-render: --out {dir}/d.exr: is a directory, not a file", {{"d.exr/", ""}}},
      {"RefLutOutIsADirectory", "sky-ref", {"lut", "transmittance", "--width", "8", "--height", "4", "--out", "{dir}/d.exr"},
       2, "sky-ref lut: --out {dir}/d.exr: is a directory, not a file", {{"d.exr/", ""}}},
      // Exit 0 with NaN pixels before.
      {"PlanetRadius1e300", "sky-render",
       with({"--atmosphere", "{dir}/a.json", "--out", "{dir}/x.exr"}, kSmall), 2,
       "{dir}/a.json: bottom_radius_m must be in [1000, 1e+08] m (got 1e+300)",
       {{"a.json", atm(R"("bottom_radius_m": 6360e3, "top_radius_m": 6420e3)",
                       R"("bottom_radius_m": 1e300, "top_radius_m": 1.0000001e300)")}}},
      {"SolarIrradiance1e39", "sky-render", with({"--atmosphere", "{dir}/a.json", "--out", "{dir}/x.exr"}, kSmall), 2,
       "{dir}/a.json: solar_irradiance must be in [0, 1000] W m^-2 nm^-1 (got 1e+39 at 680 nm)",
       {{"a.json", atm(R"("solar_irradiance": 1.5)", R"("solar_irradiance": 1e39)")}}},
      {"SolarIrradiance1e308", "sky-render", with({"--atmosphere", "{dir}/a.json", "--out", "{dir}/x.exr"}, kSmall), 2,
       "{dir}/a.json: solar_irradiance must be in [0, 1000] W m^-2 nm^-1 (got 1e+308 at 680 nm)",
       {{"a.json", atm(R"("solar_irradiance": 1.5)", R"("solar_irradiance": 1e308)")}}},
      {"Extinction1e300", "sky-render", with({"--atmosphere", "{dir}/a.json", "--out", "{dir}/x.exr"}, kSmall), 2,
       "{dir}/a.json: components[0].extinction must be in [0, 1] m^-1 (got 1e+300 at 680 nm)",
       {{"a.json", atm(R"("sigma_s": 1e-5)", R"("extinction": 1e300, "single_scattering_albedo": 1)")}}},
      // Accepted silently before.
      {"SlabThreadsWrapped", "sky-ref", with(kSlab, {"--threads", "4294967297"}), 2,
       "sky-ref slab: --threads must be an integer in [1, 256] (got 4294967297)"},
      {"SlabThreadsNotAnInteger", "sky-ref", with(kSlab, {"--threads", "1e12"}), 2,
       "sky-ref slab: --threads must be an integer in [1, 256] (got '1e12')"},
      {"SlabMaxOrdersNotAnInteger", "sky-ref", with(kSlab, {"--max-orders", "1e12"}), 2,
       "sky-ref slab: --max-orders must be an integer in [1, 1000000000] (got '1e12')"},
      {"SlabSeedNotAnInteger", "sky-ref", with(kSlab, {"--seed", "1e3"}), 2,
       "sky-ref slab: --seed must be an integer in [0, 9000000000000000] (got '1e3')"},
      {"SlabFlagTwice", "sky-ref", with(kSlab, {"--tau", "2"}), 2, "sky-ref slab: --tau given 2 times (once at most)"},
      {"LutFlagTwice", "sky-ref", {"lut", "transmittance", "--width", "8", "--width", "9", "--out", "{dir}/x.exr"}, 2,
       "sky-ref lut: --width given 2 times (once at most)"},
      {"SlabListTrailingComma", "sky-ref", with(kSlab, {"--mu", "0.5,"}), 2,
       "sky-ref slab: --mu must be a comma-separated list of numbers in [1e-06, 1] without empty items (got '0.5,')"},
      {"RefImageOutJpg", "sky-ref", {"image", "--scene", "{src}/demo/scenes/clouds.json", "--out", "{dir}/x.jpg"}, 2,
       "sky-ref image: --out {dir}/x.jpg: must end in .exr"},
      {"RefImageOutNoExtension", "sky-ref", {"image", "--scene", "{src}/demo/scenes/clouds.json", "--out", "{dir}/x"}, 2,
       "sky-ref image: --out {dir}/x: must end in .exr"},
      // Unclear before.
      {"RefNanNamesTheRange", "sky-ref", {"radiance", "--sun-zenith", "nan", "--view-zenith", "0"}, 2,
       "sky-ref radiance: --sun-zenith must be a number in [0, 180] (got 'nan')"},
      {"LutCosinesCheckedBeforeTheSolver", "sky-ref",
       {"lut", "multiple_scattering", "--cosines", "0", "--out", "{dir}/x.exr"}, 2,
       "sky-ref lut: --cosines must be an integer in [1, 256] (got 0)", {}, 5},
      {"LutOutputCheckedBeforeTheSolver", "sky-ref", {"lut", "multiple_scattering", "--out", "/proc/x.exr"}, 2,
       "sky-ref lut: --out /proc/x.exr: cannot create a file in /proc", {}, 5},
      // Destructive before.
      {"OutDevice", "sky-render", with({"--out", "{dir}/dev.exr"}, kSmall), 2,
       "sky-render: --out {dir}/dev.exr: is not a regular file (a device, FIFO or socket): only regular files are replaced",
       {{"dev.exr|", ""}}},
      {"RefOutDevice", "sky-ref", with(kSlab, {"--out", "/dev/null"}), 2,
       "sky-ref slab: --out /dev/null: is not a regular file (a device, FIFO or socket): only regular files are replaced"},
      {"RefOutDevFull", "sky-ref", with(kSlab, {"--out", "/dev/full"}), 2,
       "sky-ref slab: --out /dev/full: is not a regular file"},
      {"OutSymlink", "sky-render", with({"--out", "{dir}/link.exr"}, kSmall), 2,
       "sky-render: --out {dir}/link.exr: is a symbolic link: only regular files are replaced (name its target)",
       {{"target.exr", "precious"}, {"link.exr@", "target.exr"}}},
      {"StatsSymlink", "sky-render", with({"--out", "{dir}/x.exr", "--stats", "{dir}/link.json"}, kSmall), 2,
       "sky-render: --stats {dir}/link.json: is a symbolic link", {{"target.json", "precious"}, {"link.json@", "target.json"}}},
      {"OutReadOnly", "sky-render", with({"--out", "{dir}/ro.exr"}, kSmall), 2,
       "sky-render: --out {dir}/ro.exr: is read-only: not replaced", {{"ro.exr#", "precious"}}},
      {"TwoOutputsOneFile", "sky-render", with({"--out", "{dir}/x.exr", "--out", "{dir}/../" + std::string("{base}") + "/x.exr"}, kSmall),
       2, "name the same file"},
      {"StatsNamedLikeAnImage", "sky-render", with({"--out", "{dir}/x.exr", "--stats", "{dir}/x.exr"}, kSmall), 2,
       "sky-render: --stats {dir}/x.exr: must end in .json"},
      // Numbers wrapped or truncated before.
      {"SceneWidthWrapped", "sky-render", {"--scene", "{dir}/s.json", "--out", "{dir}/x.exr"}, 2,
       "{dir}/s.json: width must be an integer in [1, 8192] (got 4294967312)", {{"s.json", R"({"width": 4294967312})"}}},
      {"SceneHeightFraction", "sky-render", {"--scene", "{dir}/s.json", "--out", "{dir}/x.exr"}, 2,
       "{dir}/s.json: height must be an integer in [1, 8192] (got 64.7)", {{"s.json", R"({"height": 64.7})"}}},
      {"SceneHeightBoolean", "sky-render", {"--scene", "{dir}/s.json", "--out", "{dir}/x.exr"}, 2,
       "{dir}/s.json: height must be an integer in [1, 8192] (got true)", {{"s.json", R"({"height": true})"}}},
      {"SceneSeedWrapped", "sky-render", {"--scene", "{dir}/s.json", "--out", "{dir}/x.exr"}, 2,
       "{dir}/s.json: clouds.seed must be an integer in [0, 65535] (got 4294967296)",
       {{"s.json", R"({"clouds": {"seed": 4294967296}})"}}},
      {"SceneWidthFloatOverflow", "sky-render", {"--scene", "{dir}/s.json", "--out", "{dir}/x.exr"}, 2,
       "{dir}/s.json: width must be an integer in [1, 8192] (got 10000000000.0)", {{"s.json", R"({"width": 1e10})"}}},
      {"SceneDuplicateKey", "sky-render", {"--scene", "{dir}/s.json", "--out", "{dir}/x.exr"}, 2,
       "{dir}/s.json: width: the key is given twice in one object", {{"s.json", R"({"width": 8, "width": 9})"}}},
      // The same mistakes, the same rules in every tool.
      {"RenderDuplicate", "sky-render", {"--fov", "30", "--fov", "40", "--out", "{dir}/x.exr"}, 2,
       "sky-render: --fov given 2 times (once at most)"},
      {"DemoDuplicate", "sky-demo", {"--width", "100", "--width", "200"}, 2, "sky-demo: --width given 2 times (once at most)"},
      {"BenchDuplicate", "sky-bench", {"--frames", "1", "--frames", "2"}, 2, "sky-bench: --frames given 2 times (once at most)"},
      {"RefDuplicate", "sky-ref", {"radiance", "--sun-zenith", "10", "--sun-zenith", "20", "--view-zenith", "0"}, 2,
       "sky-ref radiance: --sun-zenith given 2 times (once at most)"},
      {"RenderIntegerFraction", "sky-render", {"--width", "64.5", "--out", "{dir}/x.exr"}, 2,
       "sky-render: --width must be an integer in [1, 8192] (got '64.5')"},
      {"DemoIntegerFraction", "sky-demo", {"--frames", "2.5"}, 2, "sky-demo: --frames must be an integer in [1, 1000000] (got '2.5')"},
      {"BenchIntegerExponent", "sky-bench", {"--frames", "1e2"}, 2, "sky-bench: --frames must be an integer in [1, 1000] (got '1e2')"},
      {"RefIntegerWrapped", "sky-ref", {"lut", "transmittance", "--width", "4294967304", "--out", "{dir}/x.exr"}, 2,
       "sky-ref lut: --width must be an integer in [1, 8192] (got 4294967304)"},
      {"RenderUnknown", "sky-render", {"--colour", "red"}, 2, "sky-render: unknown flag '--colour' for sky-render (see --help)"},
      {"DemoUnknown", "sky-demo", {"--colour", "red"}, 2, "sky-demo: unknown flag '--colour' for sky-demo (see --help)"},
      {"BenchUnknown", "sky-bench", {"--colour", "red"}, 2, "sky-bench: unknown flag '--colour' for sky-bench (see --help)"},
      {"RefUnknown", "sky-ref", {"slab", "--colour", "red"}, 2, "sky-ref slab: unknown flag '--colour' for sky-ref slab (see --help)"},
      {"RefColourTableWithoutMatrix", "sky-ref", {"colour", "--table", "{dir}/t.csv"}, 2,
       "sky-ref colour: --table needs --matrix (the fit is all it does)"},
      {"RefColourTableNotATable", "sky-ref", {"colour", "--table", "{dir}", "--matrix", "{dir}/m.csv"}, 2,
       "sky-ref colour: --table {dir}: is a directory, not a file"},
      {"RenderMissingValue", "sky-render", {"--out", "--stats", "{dir}/s.json"}, 2,
       "sky-render: --out needs a value (FILE), got the flag '--stats'"},
      {"RefMissingValue", "sky-ref", {"radiance", "--sun-zenith", "10", "--view-zenith"}, 2,
       "sky-ref radiance: --view-zenith needs a value (DEG)"},
      {"BenchOutExtension", "sky-bench", {"--out", "{dir}/x.txt"}, 2, "sky-bench: --out {dir}/x.txt: must end in .csv"},
      {"DemoScreenshotInProc", "sky-demo", {"--screenshot", "/proc/shot"}, 2,
       "sky-demo: --screenshot /proc/shot.exr: cannot create a file in /proc"},
      {"RefWavelengthsEmptyItem", "sky-ref", {"radiance", "--wavelengths", "550,,440", "--sun-zenith", "10", "--view-zenith", "0"},
       2, "sky-ref radiance: --wavelengths must be a comma-separated list of numbers in [1, 1e+06] without empty items"},
      // Successes stay successes.
      {"RenderSucceeds", "sky-render", with({"--out", "{dir}/ok.exr", "--stats", "{dir}/ok.json"}, kSmall), 0, ""},
      {"RefSlabSucceeds", "sky-ref", with(kSlab, {"--out", "{dir}/ok.csv"}), 0, ""},
      {"RefLutSucceeds", "sky-ref", {"lut", "transmittance", "--width", "8", "--height", "4", "--out", "{dir}/ok.exr"}, 0,
       ""},
  };
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ExitContract : public ::testing::TestWithParam<Case> {};

// Makes the case's files: "name" with content, "name/" a directory, "name@" a symlink to
// content, "name#" a read-only file, "name|" a FIFO.
void makeFiles(const Case& c, const std::string& dir) {
  for (const auto& [name, content] : c.files) {
    const char kind = name.back();
    const std::string base = kind == '/' || kind == '@' || kind == '#' || kind == '|' ? name.substr(0, name.size() - 1) : name;
    const std::string path = dir + "/" + base;
    if (kind == '/') {
      fs::create_directory(path);
    } else if (kind == '@') {
      fs::create_symlink(content, path);
    } else if (kind == '|') {
      ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0);
    } else {
      std::ofstream(path) << content;
      if (kind == '#') fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    }
  }
}

TEST_P(ExitContract, ExitStatusAndOneLineMessage) {
  const Case& c = GetParam();
  sky::test::TempDir dir("contract");
  const std::string d = dir.path().string();
  makeFiles(c, d);
  std::vector<std::string> argv{tool(c.tool)};
  for (std::string a : c.args) {
    const std::string base = dir.path().filename().string();
    for (size_t at = a.find("{base}"); at != std::string::npos; at = a.find("{base}")) a.replace(at, 6, base);
    argv.push_back(expand(a, d));
  }
  const auto before = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(d)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }();
  const RunResult r = sky::test::runTool(argv, d, 60);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.exit_code, c.exit_code) << "stderr: " << r.err;
  EXPECT_LE(r.seconds, c.max_seconds);
  for (const char* library : {"json.exception", "basic_filebuf", "filesystem error", "what():"}) {
    EXPECT_EQ(r.err.find(library), std::string::npos) << r.err;
  }
  if (c.exit_code == 2) {
    const std::string want = expand(c.message, d);
    EXPECT_NE(r.err.find(want), std::string::npos) << "want: " << want << "\nstderr: " << r.err;
    // One line, the whole of stderr (progress goes nowhere before the check fails).
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind(c.tool, 0), 0u) << r.err;
    // A failed run writes nothing, and leaves no temporary.
    std::vector<std::string> after;
    for (const auto& e : fs::directory_iterator(d)) after.push_back(e.path().filename().string());
    std::sort(after.begin(), after.end());
    EXPECT_EQ(after, before);
    for (const auto& [name, content] : c.files) {
      if (name.back() != '@' && name.back() != '#' && name.back() != '/' && name.back() != '|') {
        EXPECT_EQ(sky::test::readAll(d + "/" + name), content) << name;
      }
      if (name.back() == '#') {
        EXPECT_EQ(sky::test::readAll(d + "/" + name.substr(0, name.size() - 1)), content);
      }
      if (name.back() == '@') {
        EXPECT_TRUE(fs::is_symlink(d + "/" + name.substr(0, name.size() - 1)));
      }
    }
  } else {
    for (const auto& e : fs::directory_iterator(d)) {
      EXPECT_EQ(e.path().filename().string().rfind(".sky-tmp-", 0), std::string::npos) << e.path();
    }
    if (fs::exists(d + "/ok.exr") && c.tool == "sky-render") {
      const sky::Image img = sky::readImageFile(d + "/ok.exr");
      for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, ExitContract, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

}  // namespace
