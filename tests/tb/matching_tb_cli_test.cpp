// stereo_tb --model hdl|lockstep refuses issue 10's left-right check and median, whose blocks have no Verilog twin
// yet (also beside --cost census, which hdl/ has): exit status 2, one line, no report.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/scratch_dir.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;

TEST(MatchingTbCli, HdlAndLockstepRefuseTheStagesWithOneLine) {
  const fs::path binary = tooltest::toolPath("stereo_tb");
  ASSERT_TRUE(fs::exists(binary));
  const tooltest::ScratchDir dir("stereo_tb_matching_", "hdl");
  for (const char* model : {"hdl", "lockstep"})
    for (const std::vector<std::string>& stage :
         {std::vector<std::string>{"--lr-check", "0"}, {"--median", "3"}, {"--cost", "census", "--lr-check", "1"},
          {"--cost", "census", "--median", "3"}}) {
      std::vector<std::string> args{"--model", model, "--out-dir", (dir / "out").string()};
      args.insert(args.end(), stage.begin(), stage.end());
      const tooltest::ToolRun r = tooltest::runTool(binary, args, dir);
      EXPECT_EQ(r.status, 2) << model << " " << stage[0] << ": " << r.err;
      EXPECT_EQ(tooltest::countLines(r.err), 1) << r.err;
      EXPECT_NE(r.err.find("not in the HDL"), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(dir / "out" / "report.json"));
    }
}

}  // namespace
