// Rooms shared through Redis: Debian's redis-server on a loopback port, and real `shaderx3d
// serve --redis` processes with WebSocket members. Members on different servers see one
// numbering of the room's changes, in one order; a server that opens the room late (or
// again, after kill -9) gets its whole state; invites agree; a Redis that goes away is said
// to every member in an error frame, and a join while it is away is refused with words.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "muse/redis_link.h"
#include "muse/resp.h"
#include "muse/web_server.h"
#include "ws_client.h"

namespace fs = std::filesystem;
using boost::asio::ip::tcp;

namespace sx3d::muse {
namespace {

using wstest::WsClient;

std::string redis_server_path() {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/usr/sbin"}) {
    fs::path p = fs::path(dir) / "redis-server";
    if (fs::exists(p)) return p.string();
  }
  return {};
}

unsigned short free_port() {
  boost::asio::io_context io;
  tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  return a.local_endpoint().port();
}

bool answers(unsigned short port) {
  boost::asio::io_context io;
  tcp::socket s(io);
  boost::system::error_code ec;
  s.connect({boost::asio::ip::make_address("127.0.0.1"), port}, ec);
  return !ec;
}

// A child process; its stdout's first line is read when asked.
struct Process {
  pid_t pid = -1;
  int out = -1;
  Process(const std::vector<std::string>& argv) {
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
  std::string first_line() {
    std::string line;
    char c;
    while (line.find('\n') == std::string::npos && read(out, &c, 1) == 1) line += c;
    return line;
  }
  void kill_now(int signal = SIGKILL) {
    if (pid <= 0) return;
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    pid = -1;
  }
  ~Process() {
    kill_now(SIGTERM);
    if (out >= 0) close(out);
  }
};

class SharedRooms : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string redis = redis_server_path();
    if (redis.empty())
      GTEST_SKIP() << "redis-server is not installed (Debian's redis-server package; .ci/setup "
                      "installs it): rooms shared through Redis are not tested";
    root_ = fs::temp_directory_path() / ("sx3d-redis-" + std::to_string(getpid()));
    fs::create_directories(root_);
    std::ofstream(root_ / "index.html") << "<p>hello</p>";
    redis_port_ = free_port();
    redis_ = std::make_unique<Process>(std::vector<std::string>{
        redis, "--port", std::to_string(redis_port_), "--bind", "127.0.0.1", "--save", "",
        "--appendonly", "no", "--daemonize", "no"});
    for (int i = 0; i < 100 && !answers(redis_port_); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(answers(redis_port_)) << "redis-server did not start";
  }
  void TearDown() override {
    servers_.clear();
    redis_.reset();
    if (!root_.empty()) fs::remove_all(root_);
  }

  // Starts `shaderx3d serve --redis` and returns its port.
  unsigned short start_server(const std::vector<std::string>& more = {}) {
    std::vector<std::string> argv{SHADERX3D_CLI,
                                  "serve",
                                  "--port",
                                  "0",
                                  "--root",
                                  root_.string(),
                                  "--redis",
                                  "127.0.0.1:" + std::to_string(redis_port_),
                                  "--frames-per-second",
                                  "100000",
                                  "--frame-burst",
                                  "100000",
                                  "--room-linger",
                                  "0"};
    argv.insert(argv.end(), more.begin(), more.end());
    servers_.push_back(std::make_unique<Process>(argv));
    std::string line = servers_.back()->first_line();
    size_t at = line.find("127.0.0.1:");
    EXPECT_NE(at, std::string::npos) << line;
    EXPECT_NE(line.find("shared through Redis"), std::string::npos) << line;
    return at == std::string::npos ? 0
                                   : static_cast<unsigned short>(std::stoi(line.substr(at + 10)));
  }

  std::unique_ptr<WsClient> join(unsigned short port, const std::string& query,
                                 std::vector<std::string>* snapshot = nullptr) {
    auto c = wstest::ws_connect(port, "/muse/lab" + query);
    auto before = c->until_welcome();
    if (snapshot) *snapshot = before;
    return c;
  }

  // What Redis answers to one command, as RESP.
  std::string redis_says(const std::vector<std::string_view>& command) {
    boost::asio::io_context io;
    tcp::socket s(io);
    s.connect({boost::asio::ip::make_address("127.0.0.1"), redis_port_});
    boost::asio::write(s, boost::asio::buffer(resp_command(command)));
    std::string reply;
    char buf[4096];
    while (parse_resp(reply).status == RespParse::Status::more) {
      size_t n = s.read_some(boost::asio::buffer(buf));
      reply.append(buf, n);
    }
    return reply;
  }

  fs::path root_;
  unsigned short redis_port_ = 0;
  std::unique_ptr<Process> redis_;
  std::vector<std::unique_ptr<Process>> servers_;
};

// What a member saw, by number: its own frames (in the order it sent them) where acks came,
// the others' frames where they came. Members counts are skipped.
struct Numbered {
  std::map<uint64_t, std::string> by_number;
  uint64_t last = 0;
  size_t own_acked = 0;
  void read(WsClient& c, const std::vector<std::string>& sent, uint64_t until) {
    while (last < until) {
      std::string f = c.next();
      if (f.starts_with("T:members\n")) continue;
      ASSERT_FALSE(f.starts_with("T:error\n")) << f;
      ++last;
      if (f.starts_with("T:ack\n")) {
        ASSERT_EQ(f.substr(6), std::to_string(last)) << "numbers out of order";
        ASSERT_LT(own_acked, sent.size());
        by_number[last] = sent[own_acked++];
      } else {
        by_number[last] = f;
      }
    }
  }
};

TEST_F(SharedRooms, MembersOnTwoServersShareOneOrderAndLateServersGetTheState) {
  const unsigned short a_port = start_server(), b_port = start_server();
  auto a = join(a_port, "?client=pageA");
  const std::string invite = a->welcome["invite"];
  ASSERT_EQ(invite.size(), 32u);
  EXPECT_EQ(a->next(), "T:members\n1");
  // The other server's room is the same room: the invite made on A opens it, nothing else.
  auto stranger = wstest::ws_connect(b_port, "/muse/lab?invite=" + std::string(32, '0'));
  EXPECT_NE(stranger->refusal().find("the invite does not open room lab"), std::string::npos);
  auto b = join(b_port, "?client=pageB&invite=" + invite);
  EXPECT_EQ(b->welcome["epoch"], a->welcome["epoch"]);
  EXPECT_EQ(b->welcome["invite"], invite);
  EXPECT_EQ(b->next(), "T:members\n2");
  EXPECT_EQ(a->next(), "T:members\n2");

  a->send_binary("caffeine.cml\n<cml/>");
  EXPECT_EQ(b->next(), "B:caffeine.cml\n<cml/>");
  EXPECT_EQ(a->next(), "T:ack\n1");

  // Both send at once, past a checkpoint (every 256th change): each sees every number once,
  // in order, and both see the same change under each number.
  std::vector<std::string> sent_a, sent_b;
  for (int i = 0; i < 150; ++i) {
    sent_a.push_back("shader/Carbon/a" + std::to_string(i % 7) + "\n" + std::to_string(i));
    sent_b.push_back("edit\n{\"op\":\"move\",\"atom\":" + std::to_string(i % 5) +
                     ",\"x\":" + std::to_string(i) + ",\"y\":0,\"z\":0}");
  }
  std::thread ta([&] {
    for (const std::string& s : sent_a) a->send_text(s);
  });
  for (const std::string& s : sent_b) b->send_text(s);
  ta.join();
  const uint64_t total = 1 + sent_a.size() + sent_b.size();
  Numbered seen_a, seen_b;
  seen_a.last = seen_b.last = 1;
  std::thread ra([&] { seen_a.read(*a, sent_a, total); });
  seen_b.read(*b, sent_b, total);
  ra.join();
  ASSERT_EQ(seen_a.by_number.size(), total - 1);
  for (const auto& [n, frame] : seen_a.by_number) {
    std::string f = frame.starts_with("T:") ? frame.substr(2) : frame;
    std::string g =
        seen_b.by_number[n].starts_with("T:") ? seen_b.by_number[n].substr(2) : seen_b.by_number[n];
    ASSERT_EQ(f, g) << "change " << n;
  }
  EXPECT_EQ(seen_a.own_acked, sent_a.size());
  EXPECT_EQ(seen_b.own_acked, sent_b.size());

  // The room's state, as the changes in that order leave it.
  std::string expected = "T:state\n[";
  std::vector<std::string> edits, settings;
  std::map<std::string, std::string> last_edit_of_atom, last_setting;
  std::vector<std::string> atom_order, key_order;
  for (const auto& [n, frame] : seen_a.by_number) {
    std::string f = frame.starts_with("T:") ? frame.substr(2) : frame;
    std::string key = f.substr(0, f.find('\n'));
    if (key == "edit") {
      std::string atom = f.substr(f.find("\"atom\":") + 7);
      atom = atom.substr(0, atom.find(','));
      if (!last_edit_of_atom.count(atom)) atom_order.push_back(atom);
      last_edit_of_atom[atom] = f;
    } else {
      if (!last_setting.count(key)) key_order.push_back(key);
      last_setting[key] = f;
    }
  }
  std::vector<std::string> state;
  for (const std::string& atom : atom_order) state.push_back(last_edit_of_atom[atom]);
  for (const std::string& key : key_order) state.push_back(last_setting[key]);

  auto check_snapshot = [&](const std::vector<std::string>& snapshot, WsClient& c) {
    ASSERT_EQ(snapshot.size(), 2u);
    EXPECT_EQ(snapshot[0], "B:caffeine.cml\n<cml/>");
    ASSERT_TRUE(snapshot[1].starts_with("T:state\n"));
    auto got = nlohmann::json::parse(snapshot[1].substr(8));
    ASSERT_EQ(got.size(), state.size());
    for (size_t i = 0; i < state.size(); ++i) EXPECT_EQ(got[i], state[i]) << i;
    EXPECT_EQ(c.welcome["seq"], total);
    EXPECT_EQ(c.welcome["epoch"], a->welcome["epoch"]);
  };
  // The writer of change 256 left a checkpoint of the room at it.
  EXPECT_EQ(redis_says({"GET", "shaderx3d:muse:lab:snapseq"}), "$3\r\n256\r\n");
  // A third server, started now, reads the room from Redis (a checkpoint and the changes after
  // it); so does the second one for a newcomer there.
  const unsigned short c_port = start_server();
  std::vector<std::string> snapshot;
  auto c = join(c_port, "?client=pageC&invite=" + invite, &snapshot);
  check_snapshot(snapshot, *c);
  EXPECT_EQ(c->next(), "T:members\n3");
  auto d = join(b_port, "?client=pageD&invite=" + invite, &snapshot);
  check_snapshot(snapshot, *d);

  // A change on the new server reaches the first; a member leaving there is counted here.
  c->send_text("style\n\"sticks\"");
  auto next_but_members = [](WsClient& m) {
    for (;;)
      if (std::string f = m.next(); !f.starts_with("T:members\n")) return f;
  };
  EXPECT_EQ(next_but_members(*a), "T:style\n\"sticks\"");
  EXPECT_EQ(next_but_members(*c), "T:ack\n" + std::to_string(total + 1));
  c->ws.close(boost::beast::websocket::close_code::normal);
  std::string count;
  for (int i = 0; i < 3 && count != "T:members\n3"; ++i) count = a->next();
  EXPECT_EQ(count, "T:members\n3");
}

TEST_F(SharedRooms, AServerKilledAndStartedAgainLosesNothing) {
  const unsigned short a_port = start_server();
  auto a = join(a_port, "?client=pageA");
  const std::string invite = a->welcome["invite"], epoch = a->welcome["epoch"];
  a->next();  // members
  a->send_binary("water.pdb\nATOM");
  a->send_text("style\n\"spacefill\"");
  EXPECT_EQ(a->next(), "T:ack\n1");
  EXPECT_EQ(a->next(), "T:ack\n2");
  servers_.back()->kill_now(SIGKILL);
  EXPECT_THROW(a->next(), boost::system::system_error);

  // The page comes back to a server started again: same room instance, and it resumes.
  const unsigned short again = start_server();
  std::vector<std::string> missed;
  auto back =
      join(again, "?client=pageA&invite=" + invite + "&epoch=" + epoch + "&since=1", &missed);
  EXPECT_EQ(back->welcome["epoch"], epoch);
  EXPECT_EQ(back->welcome["resumed"], true);
  EXPECT_EQ(back->welcome["seq"], 2);
  ASSERT_EQ(missed.size(), 1u);
  EXPECT_EQ(missed[0], "T:ack\n2");
  // A newcomer there gets the whole state.
  std::vector<std::string> snapshot;
  auto fresh = join(again, "?client=pageB&invite=" + invite, &snapshot);
  ASSERT_EQ(snapshot.size(), 2u);
  EXPECT_EQ(snapshot[0], "B:water.pdb\nATOM");
  EXPECT_EQ(snapshot[1], "T:state\n[\"style\\n\\\"spacefill\\\"\"]");
}

TEST_F(SharedRooms, ARedisThatGoesAwayIsSaidInAnErrorFrame) {
  const unsigned short a_port = start_server({"--public"}), b_port = start_server({"--public"});
  auto a = join(a_port, "");
  auto b = join(b_port, "");
  a->send_text("style\n\"sticks\"");
  EXPECT_EQ(b->next_change(), "T:members\n2");
  EXPECT_EQ(b->next_change(), "T:style\n\"sticks\"");
  redis_->kill_now(SIGKILL);
  for (WsClient* member : {a.get(), b.get()}) {
    std::string refusal;
    for (;;) {
      refusal = member->next();
      if (refusal.starts_with("T:error\n")) break;
    }
    EXPECT_NE(refusal.find("the rooms' shared store is gone (Redis at 127.0.0.1:"),
              std::string::npos)
        << refusal;
    EXPECT_THROW(for (;;) member->next(), boost::system::system_error);
  }
  // A page joining while Redis is away is told so, then closed; the server still serves.
  auto late = wstest::ws_connect(a_port, "/muse/lab");
  std::string refusal = late->refusal();
  EXPECT_NE(refusal.find("cannot connect"), std::string::npos) << refusal;
  EXPECT_TRUE(answers(a_port));
}

TEST_F(SharedRooms, RostersAndPointersCrossServers) {
  const unsigned short a_port = start_server({"--public"}), b_port = start_server({"--public"});
  auto a = join(a_port, "?name=Ann&color=e6194b");
  const std::string ann = a->welcome["you"];
  EXPECT_EQ(a->next(), "T:members\n1");
  EXPECT_TRUE(a->next().starts_with("T:roster\n"));
  auto b = join(b_port, "?name=Bob&color=3cb44b");
  const std::string bob = b->welcome["you"];
  EXPECT_EQ(b->next(), "T:members\n2");
  const std::string both = "T:roster\n[{\"id\":\"" + bob +
                           "\",\"name\":\"Bob\",\"color\":\"#3cb44b\"},{\"id\":\"" + ann +
                           "\",\"name\":\"Ann\",\"color\":\"#e6194b\"}]";
  EXPECT_EQ(b->next(), both);  // this server's members first
  EXPECT_EQ(a->next(), "T:members\n2");
  std::string on_a = a->next();
  EXPECT_NE(on_a.find("\"name\":\"Bob\""), std::string::npos) << on_a;
  b->send_text("camera\n{\"eye\":[0,0,5]}");
  EXPECT_EQ(a->next(), "T:camera\n" + bob + "\n{\"eye\":[0,0,5]}");
  // It was not kept: a newcomer's room has nothing in it.
  std::vector<std::string> snapshot;
  auto c = join(a_port, "", &snapshot);
  EXPECT_EQ(snapshot, std::vector<std::string>{"T:state\n[]"});
  EXPECT_EQ(c->welcome["seq"], 0);
}

TEST_F(SharedRooms, ARoomsPasswordHoldsOnEveryServer) {
  const unsigned short a_port = start_server({"--public"}), b_port = start_server({"--public"});
  auto a = join(a_port, "?password=two%20words");
  for (const char* query : {"", "?password=two+word"}) {
    auto stranger = wstest::ws_connect(b_port, std::string("/muse/lab") + query);
    std::string refusal = stranger->refusal();
    EXPECT_NE(refusal.find("password"), std::string::npos) << refusal;
    EXPECT_EQ(refusal.find("two"), std::string::npos) << refusal;
  }
  auto b = join(b_port, "?password=two+words");
  EXPECT_EQ(b->welcome["epoch"], a->welcome["epoch"]);
  // Redis keeps a record of it (salt and hash), not the password.
  std::string meta = redis_says({"HGET", "shaderx3d:muse:lab:meta", "password"});
  EXPECT_EQ(meta.find("two"), std::string::npos) << meta;
  EXPECT_EQ(meta.size(), std::string("$61\r\n").size() + 61 + 2) << meta;
}

// The same, with both servers in this process (so that the sanitizers see the shared path).
TEST_F(SharedRooms, ServersInThisProcessShareTooAndSurviveRedisGoing) {
  std::vector<std::unique_ptr<WebServer>> servers;
  std::vector<std::thread> threads;
  for (int i = 0; i < 2; ++i) {
    ServerOptions options;
    options.port = 0;
    options.root = root_;
    options.redis = "redis://127.0.0.1:" + std::to_string(redis_port_);
    options.muse.public_rooms = true;
    options.muse.linger = std::chrono::milliseconds(0);
    servers.push_back(std::make_unique<WebServer>(options));
  }
  for (auto& s : servers) threads.emplace_back([&s] { s->run(false); });
  {
    auto a = join(servers[0]->port(), "?name=Ann");
    auto b = join(servers[1]->port(), "?name=Bob");
    a->send_binary("m.pdb\nATOM");
    a->send_text("pointer\n1");
    b->send_text("style\n\"x\"");
    auto next_but_presence = [](WsClient& m) {
      for (;;)
        if (std::string f = m.next(); !f.starts_with("T:members\n") && !f.starts_with("T:roster\n"))
          return f;
    };
    // The pointer is not numbered and may overtake the molecule; the two changes are numbered
    // 1 and 2 in some order, the same for both.
    std::vector<std::string> on_b{next_but_presence(*b), next_but_presence(*b),
                                  next_but_presence(*b)};
    std::vector<std::string> on_a{next_but_presence(*a), next_but_presence(*a)};
    const bool molecule_first = std::find(on_a.begin(), on_a.end(), "T:ack\n1") != on_a.end();
    std::vector<std::string> b_wants{"B:m.pdb\nATOM",
                                     "T:ack\n" + std::string(molecule_first ? "2" : "1"),
                                     "T:pointer\n" + a->welcome["you"].get<std::string>() + "\n1"};
    std::vector<std::string> a_wants{"T:ack\n" + std::string(molecule_first ? "1" : "2"),
                                     "T:style\n\"x\""};
    std::sort(on_b.begin(), on_b.end());
    std::sort(b_wants.begin(), b_wants.end());
    std::sort(on_a.begin(), on_a.end());
    std::sort(a_wants.begin(), a_wants.end());
    EXPECT_EQ(on_b, b_wants);
    EXPECT_EQ(on_a, a_wants);
    redis_->kill_now(SIGKILL);
    EXPECT_TRUE(next_but_presence(*a).starts_with("T:error\nthe rooms' shared store is gone"));
    EXPECT_TRUE(next_but_presence(*b).starts_with("T:error\nthe rooms' shared store is gone"));
  }
  for (auto& s : servers) s->stop();
  for (auto& t : threads) t.join();
}

TEST(Resp, RepliesAreParsedWithBounds) {
  auto p = parse_resp("*3\r\n$7\r\nmessage\r\n:42\r\n*-1\r\n");
  ASSERT_EQ(p.status, RespParse::Status::done);
  EXPECT_EQ(p.used, 27u);
  ASSERT_EQ(p.value.items.size(), 3u);
  EXPECT_EQ(p.value.items[0].text, "message");
  EXPECT_EQ(p.value.items[1].integer, 42);
  EXPECT_TRUE(p.value.items[2].is_nil());
  // Cut anywhere, it asks for more, and says how much at least.
  std::string whole = "$10\r\n0123456789\r\n";
  for (size_t cut = 0; cut < whole.size(); ++cut)
    EXPECT_EQ(parse_resp(whole.substr(0, cut)).status, RespParse::Status::more) << cut;
  EXPECT_EQ(parse_resp("$10\r\n01").need, whole.size());
  RespLimits small;
  small.max_bulk_bytes = 9;
  small.max_items = 2;
  small.max_depth = 2;
  EXPECT_NE(parse_resp(whole, small).error.find("bulk string of 10 bytes"), std::string::npos);
  EXPECT_NE(parse_resp("*3\r\n", small).error.find("array of 3 items"), std::string::npos);
  EXPECT_NE(parse_resp("*1\r\n*1\r\n*1\r\n:1\r\n", small).error.find("nested deeper than 2"),
            std::string::npos);
  EXPECT_NE(parse_resp("$-2\r\n").error.find("bulk string of -2"), std::string::npos);
  EXPECT_NE(parse_resp(":12x\r\n").error.find("'12x' is not a RESP number"), std::string::npos);
  EXPECT_NE(parse_resp("?\r\n").error.find("type byte 0x3f"), std::string::npos);
  EXPECT_NE(parse_resp("$2\r\nabcd").error.find("does not end in CRLF"), std::string::npos);
  EXPECT_EQ(parse_resp(std::string(70000, 'x')).status, RespParse::Status::bad);
  EXPECT_EQ(resp_command({"SET", "k", "a\r\nb"}), "*3\r\n$3\r\nSET\r\n$1\r\nk\r\n$4\r\na\r\nb\r\n");
}

TEST(Resp, RedisAddressesAreCheckedWhenGiven) {
  EXPECT_EQ(redis_address("redis://127.0.0.1:6380").endpoint.size(), sizeof(sockaddr_in));
  EXPECT_EQ(redis_address("/run/redis/redis.sock").endpoint.protocol().family(), AF_UNIX);
  EXPECT_EQ(redis_address("unix:///run/redis.sock").endpoint.protocol().family(), AF_UNIX);
  for (const char* bad : {"127.0.0.1:0", "127.0.0.1:99999", "host:port", ":6379"}) {
    try {
      redis_address(bad);
      ADD_FAILURE() << bad;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("--redis"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sx3d::muse
