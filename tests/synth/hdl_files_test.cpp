// hdl/files.f, the Verilog twin's one list of design files: Yosys elaborates stereo_top from the listed files
// alone in configurations that instantiate every block (a module missing from the list fails `hierarchy -check`,
// seen here by leaving one out), every listed file is used, and the Quartus project script names exactly the
// listed files (run under tclsh with Quartus' commands recorded instead of executed).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../support/tool_run.hpp"
#include "hdl_file_list.hpp"
#include "quartus_project.hpp"
#include "stereo/errors.hpp"
#include "stereo/process.hpp"
#include "synth_support.hpp"

namespace {

namespace fs = std::filesystem;
using Parameters = std::vector<std::pair<std::string, long long>>;

fs::path hdlDir() { return synthtest::sourceDir() / "hdl"; }

std::vector<std::string> listed() { return synth::hdlDesignFiles(hdlDir().string()); }

// Configurations that between them take every generate branch that instantiates a module: SAD with P = D, and
// census with P < D, the check, the median and SGM on all four paths.
const std::vector<Parameters>& configurations() {
  static const std::vector<Parameters> kConfigs{
      {{"WINDOW", 5}, {"DISPARITIES", 8}, {"PARALLEL_UNITS", 8}, {"MAX_WIDTH", 64}},
      {{"WINDOW", 3}, {"DISPARITIES", 8}, {"PARALLEL_UNITS", 4}, {"MAX_WIDTH", 64}, {"COST", 1},
       {"CENSUS_WINDOW", 3}, {"LR_CHECK", 1}, {"MEDIAN", 3}, {"AGGREGATION", 1}, {"SGM_PATHS", 15}}};
  return kConfigs;
}

// Yosys' front end on `sources` and `hierarchy -check -top stereo_top` at `params`; on success the source file
// of every module left under stereo_top (the modules' src attributes).
struct Elaboration {
  synth::YosysRun run;
  std::set<std::string> files;
};

Elaboration elaborate(const std::string& yosys, const fs::path& dir, const std::vector<std::string>& sources,
                      const Parameters& params) {
  std::string script;
  for (const std::string& f : sources) script += "read_verilog -sv -I" + hdlDir().string() + " " + f + "\n";
  script += "hierarchy -check -top stereo_top";
  for (const auto& [name, value] : params) script += " -chparam " + name + " " + std::to_string(value);
  script += "\nproc\nwrite_json modules.json\n";
  std::ofstream(dir / "hierarchy.ys") << script;
  Elaboration e;
  e.run = synth::runYosys(yosys, dir.string(), "hierarchy.ys", "yosys.log");
  if (e.run.status != 0) return e;
  const nlohmann::json n = synthtest::readJson(dir / "modules.json");
  for (const auto& m : n["modules"].items()) {
    const std::string src = m.value()["attributes"].value("src", "");
    e.files.insert(fs::path(src.substr(0, src.find(':'))).lexically_normal().string());
  }
  return e;
}

class HdlFileList : public ::testing::Test {
 protected:
  void SetUp() override {
    yosys_ = synthtest::yosysOrEmpty();
    if (yosys_.empty()) GTEST_SKIP() << "yosys not installed (tools/setup.sh)";
  }
  std::string yosys_;
  synthtest::Scratch scratch_;
};

TEST_F(HdlFileList, NamesEveryModuleStereoTopInstantiatesAndNoOther) {
  const std::vector<std::string> files = listed();
  std::set<std::string> used;
  for (const Parameters& params : configurations()) {
    const Elaboration e = elaborate(yosys_, scratch_.path(), files, params);
    ASSERT_EQ(e.run.status, 0) << "stereo_top does not elaborate from hdl/files.f alone: " << e.run.error;
    used.insert(e.files.begin(), e.files.end());
  }
  for (const std::string& f : files) EXPECT_EQ(used.count(f), 1U) << f << " is listed but no configuration uses it";
  EXPECT_EQ(used.size(), files.size());
}

TEST_F(HdlFileList, ElaborationFailsNamingAModuleLeftOutOfTheList) {
  // adder_tree sits deepest (stereo_top -> sad_array -> sad_unit -> adder_tree), in every configuration.
  std::vector<std::string> files;
  for (const std::string& f : listed())
    if (fs::path(f).filename() != "adder_tree.v") files.push_back(f);
  ASSERT_EQ(files.size() + 1, listed().size());
  const Elaboration e = elaborate(yosys_, scratch_.path(), files, configurations().front());
  EXPECT_NE(e.run.status, 0);
  EXPECT_NE(e.run.error.find("adder_tree"), std::string::npos) << e.run.error;
}

TEST(HdlFileListReader, BadListsAreInputErrorsNamingTheLine) {
  synthtest::Scratch scratch;
  const auto fails = [&](const std::string& text, const std::string& expected) {
    std::ofstream(scratch.path() / synth::kHdlFileList) << text;
    try {
      synth::hdlDesignFiles(scratch.path().string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const stereo::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  fails("// only a comment\n\n", "names no file");
  fails("// a\nmissing.v\n", "files.f:2: no file");
  fails("+incdir+.\n", "not a plain file name");
  std::ofstream(scratch.path() / "a.v") << "module a; endmodule\n";
  fails("a.v\n  -y lib\n", "files.f:2: '-y lib' is not a plain file name");
  std::ofstream(scratch.path() / synth::kHdlFileList) << "// design\n  a.v \n\n";
  EXPECT_EQ(synth::hdlDesignFiles(scratch.path().string()),
            std::vector<std::string>{fs::absolute(scratch.path() / "a.v").lexically_normal().string()});
}

// tclsh on PATH, or "".
std::string tclshOrEmpty() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((dir + "/tclsh").c_str(), X_OK) == 0) return dir + "/tclsh";
  return "";
}

// Runs a Quartus project script under tclsh with load_package, project_new/close, set_global_assignment and
// set_parameter recorded: returns the assignments as {name, value} and the parameters as name -> value.
struct QuartusProject {
  int status = -1;
  std::string output;
  std::vector<std::pair<std::string, std::string>> assignments;
  std::map<std::string, std::string> parameters;
};

QuartusProject runQuartusScript(const std::string& tclsh, const fs::path& dir, const fs::path& script) {
  const fs::path record = dir / "record.txt";
  std::ofstream(dir / "stub.tcl")
      << "set record [open {" << record.string() << "} w]\n"
      << "proc load_package {args} {}\nproc project_new {args} {}\nproc project_close {args} {}\n"
      << "proc set_global_assignment {-name name value} { puts $::record \"assignment $name $value\" }\n"
      << "proc set_parameter {-name name value} { puts $::record \"parameter $name $value\" }\n"
      << "source {" << script.string() << "}\nclose $record\n";
  QuartusProject p;
  p.status = stereo::runProgram({tclsh, {(dir / "stub.tcl").string()}, dir.string(), (dir / "tcl.log").string(), "", {}});
  std::ifstream log(dir / "tcl.log");
  std::stringstream text;
  text << log.rdbuf();
  p.output = text.str();
  std::ifstream in(record);
  for (std::string kind, name, value; in >> kind >> name >> std::ws && std::getline(in, value);) {
    if (kind == "assignment") p.assignments.emplace_back(name, value);
    else p.parameters[name] = value;
  }
  return p;
}

std::vector<std::string> verilogFiles(const QuartusProject& p) {
  std::vector<std::string> files;
  for (const auto& [name, value] : p.assignments)
    if (name == "VERILOG_FILE") files.push_back(fs::path(value).lexically_normal().string());
  return files;
}

TEST(QuartusProjectScript, NamesEveryListedFileInOrder) {
  const std::string tclsh = tclshOrEmpty();
  if (tclsh.empty()) GTEST_SKIP() << "tclsh not installed (tools/setup.sh)";
  synthtest::Scratch scratch;
  const QuartusProject p = runQuartusScript(tclsh, scratch.path(), hdlDir() / "quartus" / "stereo_top.tcl");
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_EQ(verilogFiles(p), listed());
}

// stereo_synth --quartus-project writes the script with the run's parameters and the SDC; under tclsh it names
// every listed file and sets each of the twelve parameters to the configuration's value (SGM on here).
TEST(QuartusProjectScript, WrittenProjectHasTheConfigurationAndEveryListedFile) {
  const std::string tclsh = tclshOrEmpty();
  if (tclsh.empty()) GTEST_SKIP() << "tclsh not installed (tools/setup.sh)";
  synthtest::Scratch scratch;
  const fs::path project = scratch.path() / "quartus";
  const tooltest::ToolRun r = tooltest::runTool(
      tooltest::toolPath("stereo_synth"),
      {"--window", "5", "--disparities", "24", "--parallel-units", "6", "--max-width", "200", "--cost", "census",
       "--census-window", "7", "--lr-check", "2", "--median", "3", "--aggregation", "sgm", "--sgm-paths", "L,TR",
       "--sgm-p1", "9", "--sgm-p2", "99", "--quartus-project", project.string()},
      scratch.path());
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::is_regular_file(project / "stereo_top.sdc"));
  const QuartusProject p = runQuartusScript(tclsh, scratch.path(), project / "stereo_top.tcl");
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_EQ(verilogFiles(p), listed());
  const std::map<std::string, std::string> expected{{"WINDOW", "5"},   {"DISPARITIES", "24"},  {"PARALLEL_UNITS", "6"},
                                                    {"MAX_WIDTH", "200"}, {"COST", "1"},       {"CENSUS_WINDOW", "7"},
                                                    {"LR_CHECK", "2"},    {"MEDIAN", "3"},         {"AGGREGATION", "1"},
                                                    {"SGM_PATHS", "9"},   {"SGM_P1", "9"},         {"SGM_P2", "99"}};
  EXPECT_EQ(p.parameters, expected);
  std::string sdc;
  for (const auto& [name, value] : p.assignments)
    if (name == "SDC_FILE") sdc = value;
  EXPECT_EQ(fs::path(sdc).lexically_normal(), (project / "stereo_top.sdc").lexically_normal());
}

TEST(QuartusProjectScript, DefaultsAreOffAndNoOutputIsBadUsage) {
  const std::string tclsh = tclshOrEmpty();
  if (tclsh.empty()) GTEST_SKIP() << "tclsh not installed (tools/setup.sh)";
  synthtest::Scratch scratch;
  const fs::path project = scratch.path() / "quartus";
  tooltest::ToolRun r = tooltest::runTool(tooltest::toolPath("stereo_synth"),
                                          {"--disparities", "16", "--parallel-units", "4", "--max-width", "128",
                                           "--quartus-project", project.string()},
                                          scratch.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const QuartusProject p = runQuartusScript(tclsh, scratch.path(), project / "stereo_top.tcl");
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_EQ(p.parameters.at("COST"), "0");
  EXPECT_EQ(p.parameters.at("LR_CHECK"), "-1");
  EXPECT_EQ(p.parameters.at("MEDIAN"), "0");
  EXPECT_EQ(p.parameters.at("AGGREGATION"), "0");
  EXPECT_EQ(p.parameters.at("PARALLEL_UNITS"), "4");
  // Neither --out-dir nor --quartus-project: nothing to do, exit 2 with one line.
  r = tooltest::runTool(tooltest::toolPath("stereo_synth"), {"--window", "5"}, scratch.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--quartus-project"), std::string::npos) << r.err;
}

TEST(QuartusProjectScript, TemplateWithoutAParameterLineIsAnInputError) {
  EXPECT_THROW(synth::quartusProjectScript("set hdl_dir x\nset_parameter -name WINDOW 9\n", "/hdl",
                                           {{"WINDOW", 5}, {"MEDIAN", 3}}, "test"),
               stereo::InputError);
  EXPECT_THROW(synth::quartusProjectScript("set_parameter -name WINDOW 9\n", "/hdl", {{"WINDOW", 5}}, "test"),
               stereo::InputError);
  const std::string s =
      synth::quartusProjectScript("set hdl_dir x\nset_parameter -name WINDOW 9\n", "/hdl", {{"WINDOW", 5}}, "test");
  EXPECT_NE(s.find("set hdl_dir {/hdl}\nset_parameter -name WINDOW 5\n"), std::string::npos) << s;
}

}  // namespace
