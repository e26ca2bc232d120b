// Scene and atmosphere files as a hostile but fair user writes them: every bad value is one line
// naming the file and the JSON path, its value and what is allowed; no library text (nlohmann's
// "[json.exception...]", std::filesystem's, "basic_filebuf::underflow") and no line break.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sky/model/atmosphere_file.h"
#include "sky/model/json_text.h"
#include "sky/scene.h"

namespace sky {
namespace {

using model::atmosphereFromJsonText;

// The error text of `f`, which must throw std::invalid_argument (and nothing else).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("WRONG EXCEPTION TYPE: ") + e.what();
  }
  return "ACCEPTED";
}

void expectCleanMessage(const std::string& m) {
  EXPECT_EQ(m.find("json.exception"), std::string::npos) << m;
  EXPECT_EQ(m.find("basic_filebuf"), std::string::npos) << m;
  EXPECT_EQ(m.find("filesystem error"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_NE(m, "ACCEPTED");
  EXPECT_EQ(m.rfind("WRONG EXCEPTION TYPE", 0), std::string::npos) << m;
}

std::string sceneError(const std::string& text) {
  const std::string m = errorOf([&] { sceneFromJson(text, "s.json"); });
  expectCleanMessage(m);
  return m;
}

TEST(HostileScene, NumbersBeyondDoubleNameTheirPath) {
  // nlohmann's DOM parser reports these as "[json.exception.out_of_range.406] number overflow
  // parsing '1e999'", without a path; the SAX reader names the field.
  EXPECT_EQ(sceneError(R"({"sun": {"zenith_deg": 1e999}})"),
            "s.json: sun.zenith_deg: the number 1e999 is beyond the range of a double");
  EXPECT_EQ(sceneError(R"({"clouds": {"wind_mps": [1, -1e999]}})"),
            "s.json: clouds.wind_mps[1]: the number -1e999 is beyond the range of a double");
  EXPECT_EQ(sceneError(R"({"width": 1e400})"), "s.json: width: the number 1e400 is beyond the range of a double");
  // Underflow reads as 0 (or a denormal) and meets the field's range like any number.
  EXPECT_EQ(sceneError(R"({"camera": {"fov_deg": 1e-999}})"), "s.json: camera.fov_deg must be in [1, 179] (got 0)");
}

TEST(HostileScene, IntegersAreWholeAndInRange) {
  EXPECT_EQ(sceneError(R"({"width": 4294967312})"), "s.json: width must be an integer in [1, 8192] (got 4294967312)");
  EXPECT_EQ(sceneError(R"({"height": 64.7})"), "s.json: height must be an integer in [1, 8192] (got 64.7)");
  EXPECT_EQ(sceneError(R"({"height": true})"), "s.json: height must be an integer in [1, 8192] (got true)");
  EXPECT_EQ(sceneError(R"({"clouds": {"seed": 4294967296}})"),
            "s.json: clouds.seed must be an integer in [0, 65535] (got 4294967296)");
  EXPECT_EQ(sceneError(R"({"width": 1e10})"), "s.json: width must be an integer in [1, 8192] (got 10000000000.0)");
  EXPECT_EQ(sceneError(R"({"width": 18446744073709551616})"),
            "s.json: width must be an integer in [1, 8192] (got 1.8446744073709552e+19)");
  EXPECT_EQ(sceneError(R"({"width": -9223372036854775809})"),
            "s.json: width must be an integer in [1, 8192] (got -9.223372036854776e+18)");
}

TEST(HostileScene, DuplicateKeysDeepNestingAndSyntax) {
  EXPECT_EQ(sceneError(R"({"width": 8, "width": 9})"), "s.json: width: the key is given twice in one object");
  EXPECT_EQ(sceneError(R"({"clouds": {"coverage": 0.5, "coverage": 0.6}})"),
            "s.json: clouds.coverage: the key is given twice in one object");
  std::string deep = "{\"sun\": ";
  for (int i = 0; i < 100; ++i) deep += "[";
  const std::string m = sceneError(deep);
  EXPECT_NE(m.find("nested deeper than 64 levels"), std::string::npos) << m;
  EXPECT_EQ(m.rfind("s.json: sun[0][0]", 0), 0u) << m;
  EXPECT_EQ(sceneError(""), "s.json: line 1, column 1: syntax error while parsing value - unexpected end of input; "
                            "expected '[', '{', or a literal");
  const std::string nul = sceneError(std::string("{\"width\": 8\0}", 13));
  EXPECT_NE(nul.find("line 1, column 12"), std::string::npos) << nul;
  EXPECT_NE(sceneError("{\"a\": \"\xff\"}").find("ill-formed UTF-8"), std::string::npos);
  sceneError("{\"width\": 8} trailing");
  sceneError("{\"width\": 8,}");
  sceneError("[1, 2]");
  sceneError("null");
}

TEST(HostileScene, FilesThatAreNotFiles) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  std::string m = errorOf([&] { loadSceneFile(dir); });
  expectCleanMessage(m);
  EXPECT_EQ(m, "--scene " + dir + ": is a directory, not a file");
  m = errorOf([&] { loadSceneFile("/nonexistent/x.json"); });
  expectCleanMessage(m);
  EXPECT_EQ(m, "--scene /nonexistent/x.json: cannot read (No such file or directory)");
  m = errorOf([&] { loadSceneFile("/dev/zero"); });  // reads 16 MiB of zeros, then stops
  expectCleanMessage(m);
  EXPECT_NE(m.find("larger than 16 MiB"), std::string::npos) << m;
  m = errorOf([&] { loadSceneFile("/dev/null"); });
  expectCleanMessage(m);
  EXPECT_NE(m.find("/dev/null: line 1, column 1: syntax error"), std::string::npos) << m;
}

// A small valid atmosphere; each test replaces one value.
const char* kAtmosphere = R"({ "name": "t", "bottom_radius_m": 6360e3, "top_radius_m": 6420e3, "solar_irradiance": 1.5,
  "ground_albedo": 0.1, "components": [
    { "name": "air", "sigma_s": 1e-5, "density": { "type": "exponential", "scale_height_m": 8000 },
      "phase": { "type": "rayleigh" } },
    { "name": "haze", "extinction": 1e-5, "single_scattering_albedo": 0.9,
      "density": { "type": "exponential", "scale_height_m": 1200 }, "phase": { "type": "henyey-greenstein", "g": 0.7 } } ] })";

std::string replaced(const std::string& what, const std::string& with) {
  std::string s = kAtmosphere;
  const size_t at = s.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return s.replace(at, what.size(), with);
}

std::string atmosphereError(const std::string& text) {
  const std::string m = errorOf([&] { atmosphereFromJsonText(text, {680, 550, 440}, "a.json"); });
  expectCleanMessage(m);
  return m;
}

TEST(HostileAtmosphere, TheBaseFileIsAccepted) {
  EXPECT_NO_THROW(atmosphereFromJsonText(kAtmosphere, {680, 550, 440}, "a.json"));
}

TEST(HostileAtmosphere, WrongTypesNameTheField) {
  // Was "[json.exception.type_error.302] type must be string, but is number" (exit 1).
  EXPECT_EQ(atmosphereError(replaced(R"("name": "t")", R"("name": 5)")), "a.json: name must be a string (got 5)");
  EXPECT_EQ(atmosphereError(replaced(R"("name": "air")", R"("name": ["air"])")),
            "a.json: components[0].name must be a string (got [\"air\"])");
  EXPECT_EQ(atmosphereError(replaced(R"("scale_height_m": 8000)", R"("scale_height_m": "8000")")),
            "a.json: components[0].density.scale_height_m must be a number in [1, 1e+07] m (got \"8000\")");
  EXPECT_EQ(atmosphereError(replaced(R"("components": [)", R"("components": [ 7, )")),
            "a.json: components[0] must be an object (got 7)");
  EXPECT_EQ(atmosphereError(replaced(R"("g": 0.7)", R"("g": null)")),
            "a.json: components[1].phase.g must be a number in [-0.9999, 0.9999] (got null)");
  EXPECT_EQ(atmosphereError(replaced(R"("solar_irradiance": 1.5)", R"("solar_irradiance": true)")),
            "a.json: solar_irradiance must be a number or an object with constant|power_law|table|values (got true)");
  EXPECT_EQ(atmosphereError(replaced(R"("type": "rayleigh")", R"("type": "rayleigh", "colour": 1)")),
            "a.json: unknown field components[0].phase.colour (allowed: type, g, g_back, weight, diameter_um)");
  EXPECT_EQ(atmosphereError(replaced(R"("sigma_s": 1e-5)", R"("sigma_s": {"power_law": {"at_reference": 1e-5}})")),
            "a.json: components[0].sigma_s.power_law.reference_nm is missing (a number in [1, 1e+06] nm)");
  EXPECT_EQ(atmosphereError(replaced(R"("sigma_s": 1e-5)", R"("sigma_s": 1e999)")),
            "a.json: components[0].sigma_s: the number 1e999 is beyond the range of a double");
}

TEST(HostileAtmosphere, PhysicalLimitsNameTheFieldValueAndRange) {
  // Each was accepted and rendered NaN (exit 0).
  EXPECT_EQ(atmosphereError(replaced(R"("bottom_radius_m": 6360e3)", R"("bottom_radius_m": 1e300)")),
            "a.json: bottom_radius_m must be in [1000, 1e+08] m (got 1e+300)");
  EXPECT_EQ(atmosphereError(replaced(R"("solar_irradiance": 1.5)", R"("solar_irradiance": 1e39)")),
            "a.json: solar_irradiance must be in [0, 1000] W m^-2 nm^-1 (got 1e+39 at 680 nm)");
  EXPECT_EQ(atmosphereError(replaced(R"("solar_irradiance": 1.5)", R"("solar_irradiance": 1e308)")),
            "a.json: solar_irradiance must be in [0, 1000] W m^-2 nm^-1 (got 1e+308 at 680 nm)");
  EXPECT_EQ(atmosphereError(replaced(R"("extinction": 1e-5)", R"("extinction": 1e300)")),
            "a.json: components[1].extinction must be in [0, 1] m^-1 (got 1e+300 at 680 nm)");
  EXPECT_EQ(atmosphereError(replaced(R"("top_radius_m": 6420e3)", R"("top_radius_m": 6360e3)")),
            "a.json: top_radius_m must lie [100, 1e+07] m above bottom_radius_m (6.36e+06 m) (got 6.36e+06, 0 m above)");
  EXPECT_EQ(atmosphereError(replaced(R"("scale_height_m": 8000)", R"("scale_height_m": 1e-300)")),
            "a.json: components[0].density.scale_height_m must be in [1, 1e+07] m (got 1e-300)");
  EXPECT_EQ(atmosphereError(replaced(R"("g": 0.7)", R"("g": 0.99999)")),
            "a.json: components[1].phase.g must be in [-0.9999, 0.9999] (got 0.99999)");
  // A power law whose value overflows: the resolved coefficient names the field.
  EXPECT_EQ(atmosphereError(replaced(R"("sigma_s": 1e-5)",
                                     R"("sigma_s": {"power_law": {"at_reference": 1, "reference_nm": 1, "exponent": 20}})")),
            "a.json: components[0].sigma_s must be in [0, 1] m^-1 (got 4.46867e+56 at 680 nm)");
  EXPECT_EQ(atmosphereError(replaced(R"("sigma_s": 1e-5)", R"("sigma_s": {"constant": 1e-5, "scale": 1e308})")),
            "a.json: components[0].sigma_s must be in [0, 1] m^-1 (got 1e+303 at 680 nm)");
  // Grid sizes are integers (1e12 was a float-to-int overflow, undefined behaviour).
  EXPECT_EQ(atmosphereError(replaced(R"({ "type": "exponential", "scale_height_m": 8000 })",
                                     R"({ "type": "grid", "nx": 1e12, "ny": 1, "nz": 1, "lo_m": [0,0,0],
                                          "hi_m": [1,1,1], "values": [1] })")),
            "a.json: components[0].density.nx must be an integer in [1, 1024] (got 1000000000000.0)");
}

TEST(HostileAtmosphere, PresetsPassTheLimits) {
  for (const std::string& name : model::presetNames()) {
    EXPECT_NO_THROW(model::loadPreset(name, {680, 550, 440})) << name;
  }
}

}  // namespace
}  // namespace sky
