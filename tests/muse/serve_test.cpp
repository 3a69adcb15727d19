// `shaderx3d serve` as a process: its bound flags, and the accept loop when the process has no
// descriptor left (it must pause, not spin, and answer again once some are free).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;
using boost::asio::ip::tcp;

namespace {

int exit_code_of(const std::string& arguments, std::string* output = nullptr) {
  std::string command = std::string(SHADERX3D_CLI) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  int status = pclose(pipe);
  if (output) *output = out;
  return WEXITSTATUS(status);
}

TEST(Serve, BoundFlagsAreCheckedAndDocumented) {
  std::string help;
  EXPECT_EQ(exit_code_of("serve --help", &help), 0);
  for (const char* flag :
       {"--public", "--allow-origin", "--server-name", "--frame-ancestors", "--max-molecule",
        "--max-room", "--max-keys", "--max-connection-bytes", "--max-server-bytes",
        "--frames-per-second", "--max-connections", "--max-connections-per-address"})
    EXPECT_NE(help.find(flag), std::string::npos) << flag;
  EXPECT_NE(help.find("(default 256M)"), std::string::npos) << help;
  std::string out;
  EXPECT_EQ(exit_code_of("serve --port 0 --max-molecule 12X", &out), 2);
  EXPECT_NE(out.find("--max-molecule must be a size"), std::string::npos) << out;
  EXPECT_EQ(exit_code_of("serve --port 0 --max-molecule 1G --max-room 10M", &out), 2);
  EXPECT_NE(out.find("--max-room must be at least --max-molecule"), std::string::npos) << out;
}

// CPU seconds the process has used (user + system).
double cpu_seconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), {});
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  unsigned long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14) utime = std::stoul(field);
    if (i == 15) stime = std::stoul(field);
  }
  return double(utime + stime) / double(sysconf(_SC_CLK_TCK));
}

TEST(Serve, OutOfDescriptorsItPausesInsteadOfSpinning) {
  fs::path root = fs::temp_directory_path() / ("sx3d-serve-fd-" + std::to_string(getpid()));
  fs::create_directories(root);
  std::ofstream(root / "index.html") << "<p>hello</p>";
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    rlimit limit{32, 32};
    setrlimit(RLIMIT_NOFILE, &limit);
    dup2(out[1], 1);
    close(out[0]);
    execl(SHADERX3D_CLI, SHADERX3D_CLI, "serve", "--port", "0", "--root", root.c_str(),
          "--max-connections", "1000", "--max-connections-per-address", "1000", nullptr);
    _exit(127);
  }
  close(out[1]);
  std::string line;
  char c;
  while (line.find('\n') == std::string::npos && read(out[0], &c, 1) == 1) line += c;
  size_t at = line.find("127.0.0.1:");
  ASSERT_NE(at, std::string::npos) << line;
  auto port = static_cast<unsigned short>(std::stoi(line.substr(at + 10)));

  boost::asio::io_context io;
  std::vector<std::unique_ptr<tcp::socket>> held;
  for (int i = 0; i < 60; ++i) {  // more than the server has descriptors for
    held.push_back(std::make_unique<tcp::socket>(io));
    held.back()->connect({boost::asio::ip::make_address("127.0.0.1"), port});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  double before = cpu_seconds(pid);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  double used = cpu_seconds(pid) - before;
  EXPECT_LT(used, 0.3) << "the accept loop spins";
  held.clear();  // descriptors come free: the server answers again
  tcp::socket socket(io);
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  timeval timeout{10, 0};
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  std::string request = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  boost::asio::write(socket, boost::asio::buffer(request));
  std::string answer;
  boost::system::error_code ec;
  char buf[4096];
  for (;;) {
    size_t n = socket.read_some(boost::asio::buffer(buf), ec);
    answer.append(buf, n);
    if (ec) break;
  }
  EXPECT_NE(answer.find("HTTP/1.1 200"), std::string::npos) << answer;
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  close(out[0]);
  fs::remove_all(root);
}

}  // namespace
