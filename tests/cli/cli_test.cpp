// The CLI as a user runs it: exit codes 0 / 1 / 2, --help, --version, and a clean stop of
// `serve` on SIGTERM.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace {

struct CliRun {
  int exit_code;
  std::string output;  // stdout and stderr together
};

CliRun run(const std::string& arguments) {
  std::string command = std::string(SHADERX3D_CLI) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) output.append(buf.data(), n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

TEST(Cli, HelpVersionAndUsageErrors) {
  CliRun help = run("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("serve"), std::string::npos);
  CliRun version = run("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("shaderx3d 0."), std::string::npos);
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("no-such-command").exit_code, 2);
  EXPECT_EQ(run("serve --port 70000").exit_code, 2);
  EXPECT_EQ(run("serve --bogus").exit_code, 2);
  CliRun bad_root = run("serve --port 0 --root /nonexistent/sx3d");
  EXPECT_EQ(bad_root.exit_code, 1);
  EXPECT_NE(bad_root.output.find("is not a folder"), std::string::npos);
}

TEST(Cli, ServeStopsCleanlyOnSigterm) {
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    int null = open("/dev/null", 1);
    dup2(null, 1);
    execl(SHADERX3D_CLI, SHADERX3D_CLI, "serve", "--port", "0", "--root", "/tmp", nullptr);
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  int status = 0;
  for (int i = 0; i < 50 && waitpid(pid, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(WIFEXITED(status)) << "serve did not exit on SIGTERM";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(Cli, SlcFindsIncludesBesideTheInputAndInIncludeFolders) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("sx3d-cli-include-" + std::to_string(getpid()));
  fs::create_directories(dir / "lib");
  std::ofstream(dir / "lib" / "common.hlsl") << "float4 tint(float4 c) { return c * 0.5; }\n";
  std::ofstream(dir / "beside.hlsl") << "#include \"lib/common.hlsl\"\nfloat4 main(float4 c : "
                                        "COLOR0) : COLOR { return tint(c); }\n";
  std::ofstream(dir / "elsewhere.hlsl")
      << "#include \"common.hlsl\"\nfloat4 main(float4 c : COLOR0) : COLOR { return tint(c); }\n";
  std::string slc = "slc --from hlsl --stage fragment --validate ";
  CliRun beside = run(slc + (dir / "beside.hlsl").string());
  EXPECT_EQ(beside.exit_code, 0) << beside.output;
  EXPECT_NE(beside.output.find("vec4 tint(vec4 c)"), std::string::npos) << beside.output;
  EXPECT_NE(beside.output.find("accepted"), std::string::npos) << beside.output;
  CliRun missing = run(slc + (dir / "elsewhere.hlsl").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("elsewhere.hlsl:1:"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("common.hlsl"), std::string::npos) << missing.output;
  CliRun with_dir =
      run(slc + "-I " + (dir / "lib").string() + " " + (dir / "elsewhere.hlsl").string());
  EXPECT_EQ(with_dir.exit_code, 0) << with_dir.output;
  fs::remove_all(dir);
}

}  // namespace
