// MUSE under load on loopback: C clients (50) each send S changes a second (20) for T seconds
// (10; SHADERX3D_MUSE_SECONDS sets it, the figure is 60) to one room, through one
// `shaderx3d serve`, then through two servers sharing a redis-server (clients alternate
// between them). Each client checks that it sees every number of the room once and in order
// (as its own ack or another's change); counters: changes relayed, latency from a change's
// send to its arrival at each other client (p50, p99, max, over every pair), and each
// server's CPU seconds and peak RSS. A benchmark, not a test: nothing here is asserted on
// time. The CLI is $SHADERX3D_CLI, else build/native/shaderx3d.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = boost::asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

struct Child {
  pid_t pid = -1;
  int out = -1;
  explicit Child(const std::vector<std::string>& argv) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid = fork();
    if (pid == 0) {
      dup2(fds[1], 1);
      close(fds[0]);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    close(fds[1]);
    out = fds[0];
  }
  unsigned short port_from_first_line() {
    std::string line;
    char c;
    while (line.find('\n') == std::string::npos && read(out, &c, 1) == 1) line += c;
    size_t at = line.find("127.0.0.1:");
    return at == std::string::npos ? 0
                                   : static_cast<unsigned short>(std::stoi(line.substr(at + 10)));
  }
  double cpu_seconds() const {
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
  double peak_rss_mib() const {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line))
      if (line.starts_with("VmHWM:")) return std::stod(line.substr(6)) / 1024;
    return 0;
  }
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
    if (out >= 0) close(out);
  }
};

unsigned short free_port() {
  boost::asio::io_context io;
  tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  return a.local_endpoint().port();
}

// One member: sends its changes on a timer, reads everything, checks the numbering.
struct LoadClient {
  boost::asio::io_context io;
  websocket::stream<tcp::socket> ws{io};
  boost::asio::steady_timer timer{io}, deadline{io};
  beast::flat_buffer buffer;
  std::string key;
  int sent = 0, to_send = 0;
  double period_s = 0;
  Clock::time_point epoch, start;
  uint64_t last = 0;  // the last number seen
  size_t expected = 0, numbered = 0;
  bool ok = true;
  std::string problem;
  std::vector<double> latencies_ms;
  std::deque<std::string> outgoing;
  bool writing = false;

  void read() {
    ws.async_read(buffer, [this](beast::error_code ec, size_t) {
      if (ec) {
        if (numbered < expected) fail("read: " + ec.message());
        deadline.cancel();
        timer.cancel();
        return;
      }
      std::string f = beast::buffers_to_string(buffer.data());
      buffer.consume(buffer.size());
      if (f.starts_with("ack\n")) {
        number(std::stoull(f.substr(4)));
      } else if (f.starts_with("bench/")) {
        number(last + 1);
        size_t space = f.find(' ');
        auto sent_ns = std::stoll(f.substr(space + 1, f.size() - space - 2));
        latencies_ms.push_back(double((Clock::now() - epoch).count() - sent_ns) / 1e6);
      } else if (f.starts_with("error\n")) {
        fail(f);
      }
      if (numbered >= expected) {
        deadline.cancel();
        return ws.async_close(websocket::close_code::normal, [](auto) {});
      }
      read();
    });
  }
  void number(uint64_t n) {
    if (n != last + 1) fail("number " + std::to_string(n) + " after " + std::to_string(last));
    last = n;
    ++numbered;
  }
  void fail(std::string why) {
    if (ok) problem = std::move(why);
    ok = false;
  }
  void tick() {
    if (sent >= to_send) return;
    ++sent;
    const long long ns = (Clock::now() - epoch).count();
    outgoing.push_back(key + "\n[" + std::to_string(sent) + " " + std::to_string(ns) + "]");
    write();
    timer.expires_at(start + std::chrono::microseconds(int64_t(sent * period_s * 1e6)));
    timer.async_wait([this](beast::error_code ec) {
      if (!ec) tick();
    });
  }
  void write() {
    if (writing || outgoing.empty()) return;
    writing = true;
    ws.text(true);
    ws.async_write(boost::asio::buffer(outgoing.front()), [this](beast::error_code ec, size_t) {
      writing = false;
      if (ec) return fail("write: " + ec.message());
      outgoing.pop_front();
      write();
    });
  }
};

double percentile(std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  size_t i = std::min(v.size() - 1, size_t(p * double(v.size())));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(i), v.end());
  return v[i];
}

void run_load(benchmark::State& state, bool through_redis) {
  const std::string cli = std::getenv("SHADERX3D_CLI")
                              ? std::getenv("SHADERX3D_CLI")
                              : std::string(SHADERX3D_SOURCE_DIR) + "/build/native/shaderx3d";
  const int clients = env_int("SHADERX3D_MUSE_CLIENTS", 50);
  const int per_second = env_int("SHADERX3D_MUSE_RATE", 20);
  const int seconds = env_int("SHADERX3D_MUSE_SECONDS", 10);
  fs::path root = fs::temp_directory_path() / ("sx3d-load-" + std::to_string(getpid()));
  fs::create_directories(root);
  std::ofstream(root / "index.html") << "<p>load</p>";
  std::unique_ptr<Child> redis;
  std::vector<std::string> serve{cli,           "serve",    "--port",        "0", "--root",
                                 root.string(), "--public", "--room-linger", "0"};
  if (through_redis) {
    if (!fs::exists("/usr/bin/redis-server")) {
      state.SkipWithError("redis-server is not installed");
      return;
    }
    const unsigned short port = free_port();
    redis = std::make_unique<Child>(
        std::vector<std::string>{"/usr/bin/redis-server", "--port", std::to_string(port), "--bind",
                                 "127.0.0.1", "--save", "", "--appendonly", "no"});
    for (int i = 0; i < 100; ++i) {
      boost::asio::io_context io;
      tcp::socket s(io);
      boost::system::error_code ec;
      s.connect({boost::asio::ip::make_address("127.0.0.1"), port}, ec);
      if (!ec) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    serve.push_back("--redis");
    serve.push_back("127.0.0.1:" + std::to_string(port));
  }
  std::vector<std::unique_ptr<Child>> servers;
  std::vector<unsigned short> ports;
  for (int i = 0; i < (through_redis ? 2 : 1); ++i) {
    servers.push_back(std::make_unique<Child>(serve));
    ports.push_back(servers.back()->port_from_first_line());
  }
  for (auto _ : state) {
    const size_t total = size_t(clients) * size_t(per_second) * size_t(seconds);
    std::vector<std::unique_ptr<LoadClient>> members;
    const auto epoch = Clock::now();
    for (int i = 0; i < clients; ++i) {
      auto c = std::make_unique<LoadClient>();
      auto& socket = c->ws.next_layer();
      socket.connect({boost::asio::ip::make_address("127.0.0.1"), ports[size_t(i) % ports.size()]});
      socket.set_option(tcp::no_delay(true));
      c->ws.handshake("127.0.0.1", "/muse/load");
      // The state, the welcome and the first counts, before the load starts.
      for (;;) {
        beast::flat_buffer b;
        c->ws.read(b);
        if (beast::buffers_to_string(b.data()).starts_with("welcome\n")) break;
      }
      c->key = "bench/c" + std::to_string(i);
      c->to_send = per_second * seconds;
      c->period_s = 1.0 / per_second;
      c->epoch = epoch;
      c->expected = total;
      members.push_back(std::move(c));
    }
    const double cpu_before = [&] {
      double s = 0;
      for (auto& p : servers) s += p->cpu_seconds();
      return s;
    }();
    std::vector<std::thread> threads;
    const auto start = Clock::now() + std::chrono::milliseconds(200);
    for (auto& c : members) {
      threads.emplace_back([&c, start] {
        c->start = start;
        c->timer.expires_at(start);
        c->timer.async_wait([&c](beast::error_code ec) {
          if (!ec) c->tick();
        });
        c->read();
        // A server that falls behind for good must not hang the benchmark.
        c->deadline.expires_at(start +
                               std::chrono::seconds(c->to_send / int(1 / c->period_s) + 30));
        c->deadline.async_wait([&c](beast::error_code ec) {
          if (ec) return;
          c->fail("no end within 30 s after the last change");
          beast::get_lowest_layer(c->ws).close();
          c->timer.cancel();
        });
        c->io.run();
      });
    }
    for (auto& t : threads) t.join();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    double cpu = -cpu_before;
    for (auto& p : servers) cpu += p->cpu_seconds();
    std::vector<double> all;
    size_t bad = 0;
    std::string problem;
    for (auto& c : members) {
      all.insert(all.end(), c->latencies_ms.begin(), c->latencies_ms.end());
      if (!c->ok || c->numbered != total) {
        ++bad;
        if (problem.empty()) problem = c->problem;
      }
    }
    if (bad)
      state.SkipWithError(("clients that missed or misordered changes: " + std::to_string(bad) +
                           " (" + problem + ")")
                              .c_str());
    state.counters["changes"] = double(total);
    state.counters["changes/s"] = double(total) / elapsed;
    state.counters["deliveries"] = double(all.size());
    state.counters["p50_ms"] = percentile(all, 0.50);
    state.counters["p99_ms"] = percentile(all, 0.99);
    state.counters["max_ms"] = all.empty() ? 0 : *std::max_element(all.begin(), all.end());
    state.counters["server_cpu_s"] = cpu;
    double rss = 0;
    for (auto& p : servers) rss = std::max(rss, p->peak_rss_mib());
    state.counters["server_rss_mib"] = rss;
  }
  fs::remove_all(root);
}

void BM_OneServer(benchmark::State& state) {
  run_load(state, false);
}
void BM_TwoServersAndRedis(benchmark::State& state) {
  run_load(state, true);
}
BENCHMARK(BM_OneServer)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_TwoServersAndRedis)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
