// MUSE rooms: the room's rules on their own, then real WebSocket clients (Boost.Beast) against
// the real server on a loopback port: what one member sends the others get, a newcomer gets
// the snapshot, every refusal is an error frame (before any close), stalled members are
// dropped without harm to the others, and members that come back resume.
#include <gtest/gtest.h>

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "muse/muse_session.h"
#include "muse/room.h"
#include "muse/web_server.h"
#include "ws_client.h"

namespace fs = std::filesystem;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using boost::asio::ip::tcp;

namespace sx3d::muse {
namespace {

RoomMessage text(std::string s) {
  return {false, std::make_shared<const std::string>(std::move(s))};
}
RoomMessage binary(std::string s) {
  return {true, std::make_shared<const std::string>(std::move(s))};
}

TEST(Room, NamesAreWhatAPersonTypes) {
  EXPECT_TRUE(valid_room_name("lab-42_b"));
  EXPECT_FALSE(valid_room_name(""));
  EXPECT_FALSE(valid_room_name("../x"));
  EXPECT_FALSE(valid_room_name(std::string(65, 'a')));
  EXPECT_EQ(muse_room_of("/muse/lab?x=1"), "lab");
  EXPECT_EQ(muse_room_of("/muse/"), "");
  EXPECT_EQ(muse_room_of("/other/lab"), "");
}

TEST(Room, KeepsTheLatestValueOfEachKeyAndTheMoleculeFirst) {
  Room room;
  RoomLimits limits;
  EXPECT_EQ(accept_frame(room, text("style\n\"spacefill\""), limits), "");
  EXPECT_EQ(accept_frame(room, text("shader/Carbon/phongN\n64"), limits), "");
  EXPECT_EQ(accept_frame(room, text("style\n\"sticks\""), limits), "");
  EXPECT_EQ(accept_frame(room, text("highlight\n12"), limits), "");
  EXPECT_EQ(accept_frame(room, binary("1crn.pdb\nATOM..."), limits), "");
  std::vector<RoomMessage> s = snapshot(room);
  ASSERT_EQ(s.size(), 3u);  // the new molecule dropped the highlight of the old one
  EXPECT_TRUE(s[0].binary);
  EXPECT_EQ(*s[0].data, "1crn.pdb\nATOM...");
  EXPECT_EQ(*s[1].data, "style\n\"sticks\"");
  EXPECT_EQ(*s[2].data, "shader/Carbon/phongN\n64");
}

TEST(Room, KeepsEveryEditInOrderUntilTheNextMolecule) {
  Room room;
  RoomLimits limits;
  const std::string add = R"(edit
{"op":"add","atom":327,"element":"O","bondTo":0,"x":1,"y":2,"z":3})";
  const std::string move = "edit\n{\"op\":\"move\",\"atom\":327,\"x\":4,\"y\":5,\"z\":6}";
  const std::string move_other = "edit\n{\"op\":\"move\",\"atom\":5,\"x\":4,\"y\":5,\"z\":6}";
  limits.max_edit_log_bytes = add.size() + move.size() + 10;  // room for these two only
  ASSERT_EQ(accept_frame(room, binary("1crn.pdb\nATOM..."), limits), "");
  ASSERT_EQ(accept_frame(room, text("highlight\n327"), limits), "");
  ASSERT_EQ(accept_frame(room, text(add), limits), "");
  ASSERT_EQ(accept_frame(room, text(move), limits), "");
  std::vector<RoomMessage> s = snapshot(room);
  // Edits follow the molecule and come before the settings (the highlight names atom 327,
  // which the first edit adds).
  ASSERT_EQ(s.size(), 4u);
  EXPECT_TRUE(s[0].binary);
  EXPECT_EQ(*s[1].data, add);
  EXPECT_EQ(*s[2].data, move);
  EXPECT_EQ(*s[3].data, "highlight\n327");
  // The log is bounded; past it the room refuses with what to do.
  std::string refused = accept_frame(room, text(move_other), limits);
  EXPECT_NE(refused.find("bytes of edits per molecule"), std::string::npos) << refused;
  EXPECT_EQ(snapshot(room).size(), 4u);
  // A new molecule starts a new log.
  ASSERT_EQ(accept_frame(room, binary("caffeine.cml\n<cml/>"), limits), "");
  EXPECT_TRUE(room.edits.empty());
  ASSERT_EQ(accept_frame(room, text(move), limits), "");
  EXPECT_EQ(snapshot(room).size(), 2u);
}

TEST(Room, AMoveOfAnAtomAlreadyMovedReplacesThatMove) {
  Room room;
  RoomLimits limits;
  auto move = [](int atom, int x) {
    return "edit\n{\"op\":\"move\",\"atom\":" + std::to_string(atom) +
           ",\"x\":" + std::to_string(x) + ",\"y\":0,\"z\":0}";
  };
  const std::string add = R"(edit
{"op":"add","atom":327,"element":"O","bondTo":3,"x":1,"y":2,"z":3})";
  ASSERT_EQ(accept_frame(room, binary("1crn.pdb\nATOM..."), limits), "");
  for (int x = 0; x < 1000; ++x) ASSERT_EQ(accept_frame(room, text(move(3, x)), limits), "");
  ASSERT_EQ(accept_frame(room, text(add), limits), "");
  for (int x = 0; x < 10; ++x) {
    ASSERT_EQ(accept_frame(room, text(move(327, x)), limits), "");
    ASSERT_EQ(accept_frame(room, text(move(3, 2000 + x)), limits), "");
  }
  ASSERT_EQ(accept_frame(room, text("edit\n{\"atom\":3,\"op\":\"move\"}"), limits), "");
  // Atom 3's last move where its first stood, the add, the added atom's last move, and the
  // frame in another form, kept as it came.
  std::vector<RoomMessage> s = snapshot(room);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(*s[1].data, move(3, 2009));
  EXPECT_EQ(*s[2].data, add);
  EXPECT_EQ(*s[3].data, move(327, 9));
  EXPECT_EQ(*s[4].data, "edit\n{\"atom\":3,\"op\":\"move\"}");
  size_t bytes = 0;
  for (const Frame& e : room.edits) bytes += e->size();
  EXPECT_EQ(room.edit_bytes, bytes);
  // A new molecule forgets them.
  ASSERT_EQ(accept_frame(room, binary("1crn.pdb\nATOM..."), limits), "");
  ASSERT_EQ(accept_frame(room, text(move(3, 1)), limits), "");
  EXPECT_EQ(snapshot(room).size(), 2u);
}

TEST(Room, RefusesMalformedAndOversizedFramesWithAReason) {
  Room room;
  RoomLimits limits;
  limits.max_text_bytes = 32;
  limits.max_molecule_bytes = 64;
  EXPECT_NE(accept_frame(room, text("no line break"), limits), "");
  EXPECT_NE(accept_frame(room, text("bad key!\n1"), limits), "");
  EXPECT_NE(accept_frame(room, text("members\n3"), limits), "");
  EXPECT_NE(accept_frame(room, text("style\n" + std::string(40, 'x')), limits).find("at most 32"),
            std::string::npos);
  EXPECT_NE(accept_frame(room, binary("no name line"), limits), "");
  EXPECT_NE(accept_frame(room, binary("a/b.pdb\nx"), limits), "");
  EXPECT_NE(accept_frame(room, binary("big.pdb\n" + std::string(80, 'x')), limits), "");
  EXPECT_TRUE(snapshot(room).empty());
}

TEST(Room, BoundsItsKeysAndItsBytes) {
  Room room;
  RoomLimits limits;
  limits.max_keys = 3;
  limits.max_room_bytes = 200;
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(accept_frame(room, text("k" + std::to_string(i) + "\n1"), limits), "");
  std::string why = accept_frame(room, text("k3\n1"), limits);
  EXPECT_NE(why.find("at most 3 keys"), std::string::npos) << why;
  EXPECT_EQ(accept_frame(room, text("k0\n2"), limits), "");  // a key it has: replaced
  why = accept_frame(room, binary("m.pdb\n" + std::string(190, 'x')), limits);
  EXPECT_NE(why.find("over its 200 bytes"), std::string::npos) << why;
  ASSERT_EQ(accept_frame(room, binary("m.pdb\n" + std::string(150, 'x')), limits), "");
  why = accept_frame(room, text("k1\n" + std::string(60, 'y')), limits);
  EXPECT_NE(why.find("over its 200 bytes"), std::string::npos) << why;
  why = accept_frame(room, text("edit\n" + std::string(60, 'y')), limits);
  EXPECT_NE(why.find("edit refused"), std::string::npos) << why;
  size_t bytes = room.molecule->size();
  for (const auto& [key, frame] : room.settings) bytes += frame->size();
  EXPECT_EQ(room.bytes(), bytes);
  // The server's own bound, passed in by the hub, is said as such.
  why = accept_frame(room, text("k1\n22"), limits, room.bytes());
  EXPECT_NE(why.find("the server is holding"), std::string::npos) << why;
}

TEST(Room, ACompactSnapshotIsTheMoleculeAndOneStateFrame) {
  Room room;
  RoomLimits limits;
  ASSERT_EQ(accept_frame(room, binary("m.cml\n<cml/>"), limits), "");
  ASSERT_EQ(accept_frame(room, text("edit\n{\"op\":\"move\",\"atom\":1,\"x\":0}"), limits), "");
  ASSERT_EQ(accept_frame(room, text("note\n\"a \\\"quote\\\" and \\\\ \u00e9\""), limits), "");
  ASSERT_EQ(accept_frame(room, text(std::string("ctl\n\"\x01\t\"")), limits), "");
  std::vector<RoomMessage> s = compact_snapshot(room);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].binary);
  ASSERT_TRUE(s[1].data->starts_with("state\n"));
  auto state = nlohmann::json::parse(s[1].data->substr(6));
  std::vector<RoomMessage> full = snapshot(room);
  ASSERT_EQ(state.size(), full.size() - 1);
  for (size_t i = 0; i < state.size(); ++i) EXPECT_EQ(state[i], *full[i + 1].data);
  EXPECT_EQ(*compact_snapshot(Room{})[0].data, "state\n[]");
}

using Json = nlohmann::json;

class LiveRooms : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sx3d-muse-" + std::to_string(::getpid()));
    fs::create_directories(root_);
    std::ofstream(root_ / "index.html") << "<p>hello</p>";
    options_.port = 0;
    options_.root = root_;
    options_.muse.room.max_text_bytes = 1024;
    options_.muse.public_rooms = true;
    options_.muse.linger = std::chrono::milliseconds(0);
  }
  void start() {
    server_ = std::make_unique<WebServer>(options_);
    thread_ = std::thread([this] { server_->run(false); });
  }
  void TearDown() override {
    if (server_) {
      server_->stop();
      thread_.join();
    }
    fs::remove_all(root_);
  }

  using Client = wstest::WsClient;
  // A WebSocket client after its handshake to `target`; throws when the server refuses it.
  std::unique_ptr<Client> connect(const std::string& target, const std::string& origin = "",
                                  int receive_buffer = 0) {
    return wstest::ws_connect(server_->port(), target, origin, receive_buffer);
  }
  // Joins and reads the snapshot, the welcome and the members count.
  std::unique_ptr<Client> join(const std::string& room, const std::string& query = "",
                               std::vector<std::string>* snapshot = nullptr) {
    auto c = connect("/muse/" + room + query);
    auto before = c->until_welcome();
    if (snapshot) *snapshot = before;
    EXPECT_TRUE(c->next().starts_with("T:members\n"));
    return c;
  }

  ServerOptions options_;
  fs::path root_;
  std::unique_ptr<WebServer> server_;
  std::thread thread_;
};

TEST_F(LiveRooms, MembersSeeEachOthersChangesAndNewcomersTheSnapshot) {
  start();
  auto a = join("lab");
  EXPECT_EQ(a->welcome["invite"], nullptr);  // public rooms
  auto b = join("lab");
  EXPECT_EQ(a->next(), "T:members\n2");

  a->send_binary("caffeine.cml\n<cml/>");
  EXPECT_EQ(b->next(), "B:caffeine.cml\n<cml/>");
  EXPECT_EQ(a->next(), "T:ack\n1");
  b->send_text("style\n\"spacefill\"");
  EXPECT_EQ(a->next(), "T:style\n\"spacefill\"");
  EXPECT_EQ(b->next(), "T:ack\n2");

  // A bad frame: only its sender hears of it.
  a->send_text("style has no line break");
  EXPECT_EQ(a->next().substr(0, 8), "T:error\n");
  a->send_text("highlight\n7");
  EXPECT_EQ(b->next(), "T:highlight\n7");  // not the bad frame first

  // Another room hears nothing of this one.
  auto other = join("elsewhere");
  EXPECT_EQ(other->welcome["seq"], 0);

  std::vector<std::string> snapshot;
  auto c = join("lab", "", &snapshot);
  ASSERT_EQ(snapshot.size(), 2u);
  EXPECT_EQ(snapshot[0], "B:caffeine.cml\n<cml/>");
  EXPECT_EQ(snapshot[1], "T:state\n[\"style\\n\\\"spacefill\\\"\",\"highlight\\n7\"]");
  EXPECT_EQ(c->welcome["seq"], 3);
  EXPECT_EQ(a->next_change(), "T:members\n3");
  EXPECT_EQ(b->next_change(), "T:members\n3");

  c->ws.close(websocket::close_code::normal);
  EXPECT_EQ(a->next(), "T:members\n2");
}

// The remote crash of issue 14, on real sockets: members that never read reach the queue cap
// while another sends, then another leaves; the ones that read get every frame once, in order.
TEST_F(LiveRooms, StalledMembersAreDroppedAndNoOneElseMissesAFrame) {
  options_.muse.room.max_text_bytes = 64 * 1024;
  options_.muse.max_queued_frames = 8;
  options_.muse.frames_per_second = 1e6;
  options_.muse.frame_burst = 1e6;
  start();
  auto a = join("lab");
  auto s1 = connect("/muse/lab", "", 4096);  // never read (a small window fills soon)
  auto b = join("lab");
  auto x = join("lab");
  auto s2 = connect("/muse/lab", "", 4096);
  auto c = join("lab");
  constexpr int kFrames = 300;
  // The readers keep up (the sender waits for them, a few frames ahead): only the two that
  // never read fall behind.
  std::atomic<int> read_b{0}, read_c{0}, read_x{0};
  auto reader = [](Client* client, std::vector<int>* values, std::atomic<int>* count) {
    try {
      for (;;) {
        std::string f = client->next();
        if (f.starts_with("T:k\n")) {
          size_t space = f.find(' ');
          values->push_back(std::stoi(f.substr(4, space - 4)));
          ++*count;
        }
      }
    } catch (const boost::system::system_error&) {
    }
  };
  std::vector<int> got_b, got_c, got_x;
  std::thread tb(reader, b.get(), &got_b, &read_b), tc(reader, c.get(), &got_c, &read_c),
      tx(reader, x.get(), &got_x, &read_x);
  auto slowest = [&] { return std::min({read_b.load(), read_c.load(), read_x.load()}); };
  for (int i = 0; i < kFrames; ++i) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
    while (slowest() < i - 3 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    ASSERT_GE(slowest(), i - 3) << "a reader fell behind at frame " << i;
    a->send_text("k\n" + std::to_string(i) + " " + std::string(60000, 'v'));
  }
  for (int i = 0; i < 15000 && slowest() < kFrames; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  x->ws.next_layer().shutdown(
      tcp::socket::shutdown_both);  // a member leaves: the server must not fall over
  tx.join();
  std::vector<int> all(kFrames);
  for (int i = 0; i < kFrames; ++i) all[i] = i;
  EXPECT_EQ(got_x, all);
  auto d = join("lab");
  EXPECT_EQ(d->welcome["seq"], kFrames);
  std::string why;
  for (;;) {
    std::string f = s1->next();
    if (f.starts_with("T:error\n")) {
      why = f;
      break;
    }
  }
  EXPECT_NE(why.find("fell too far behind"), std::string::npos) << why;
  // b and c got every frame once, in order; the room is a, b, c and d.
  b->ws.next_layer().shutdown(tcp::socket::shutdown_both);
  c->ws.next_layer().shutdown(tcp::socket::shutdown_both);
  tb.join();
  tc.join();
  EXPECT_EQ(got_b, all);
  EXPECT_EQ(got_c, all);
  std::string count;
  for (;;) {
    count = d->next_change();
    ASSERT_TRUE(count.starts_with("T:members\n")) << count.substr(0, 40);
    if (count == "T:members\n2") break;  // b and c have gone
  }
}

TEST_F(LiveRooms, EveryRefusalSaysWhyBeforeTheClose) {
  options_.muse.room.max_molecule_bytes = 4096;
  options_.muse.room.max_room_bytes = 8192;
  options_.muse.max_queued_bytes = 16384;
  start();
  auto a = join("lab");
  // A molecule over the limit: refused from its header.
  a->send_binary("big.pdb\n" + std::string(4096, 'x'));
  std::string refusal = a->refusal();
  EXPECT_NE(refusal.find("T:error\na frame over 4096 bytes"), std::string::npos) << refusal;
  EXPECT_TRUE(refusal.ends_with("|1009")) << refusal;
  // A text frame that is not UTF-8.
  auto b = join("lab");
  b->send_text("style\n\"\xff\xfe\"");
  refusal = b->refusal();
  EXPECT_NE(refusal.find("T:error\na text frame was not UTF-8"), std::string::npos) << refusal;
  EXPECT_TRUE(refusal.ends_with("|1007")) << refusal;
  // A setting over the text limit: refused once one byte more than the limit has come.
  auto c = join("lab");
  c->send_text("style\n" + std::string(3000, 'x'));
  refusal = c->refusal();
  EXPECT_NE(refusal.find("T:error\na setting frame over 1024 bytes"), std::string::npos) << refusal;
  // The room goes on.
  auto d = join("lab");
  d->send_text("style\n\"sticks\"");
  EXPECT_EQ(d->next(), "T:ack\n1");
}

TEST_F(LiveRooms, TooManyFramesAreAnsweredWithAnError) {
  options_.muse.frames_per_second = 5;
  options_.muse.frame_burst = 3;
  start();
  auto a = join("lab");
  auto b = join("lab");
  EXPECT_EQ(a->next(), "T:members\n2");
  for (int i = 0; i < 6; ++i) a->send_text("style\n" + std::to_string(i));
  int acks = 0, errors = 0;
  for (int i = 0; i < 6; ++i) {
    std::string f = a->next();
    if (f.starts_with("T:ack\n")) ++acks;
    if (f.starts_with("T:error\ntoo many frames: at most 5 a second")) ++errors;
  }
  EXPECT_GE(acks, 3);
  EXPECT_GE(errors, 1);
  EXPECT_EQ(acks + errors, 6);
  for (int i = 0; i < acks; ++i) EXPECT_TRUE(b->next().starts_with("T:style\n"));
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // the bucket fills again
  a->send_text("style\n\"sticks\"");
  EXPECT_EQ(b->next(), "T:style\n\"sticks\"");
}

TEST_F(LiveRooms, PrivateRoomsNeedTheInviteAndRefusedNewcomersAreNoGhosts) {
  options_.muse.public_rooms = false;
  start();
  auto a = join("lab");
  std::string invite = a->welcome["invite"];
  ASSERT_EQ(invite.size(), 32u);
  for (std::string query :
       std::vector<std::string>{"", "?invite=" + std::string(32, '0'), "?invite=nope"}) {
    auto stranger = connect("/muse/lab" + query);
    try {
      stranger->send_text("style\n\"ghost\"");  // never reaches the room
    } catch (const boost::system::system_error&) {
    }
    std::string refusal = stranger->refusal();
    EXPECT_TRUE(refusal.starts_with("T:error\n")) << refusal;
    EXPECT_NE(refusal.find("invite"), std::string::npos) << refusal;
    EXPECT_TRUE(refusal.ends_with("|1008")) << refusal;
  }
  auto b = join("lab", "?invite=" + invite);
  EXPECT_EQ(b->welcome["invite"], invite);
  EXPECT_EQ(a->next(), "T:members\n2");  // the first thing a hears since: no ghost frame
  b->send_text("style\n\"sticks\"");
  EXPECT_EQ(a->next(), "T:style\n\"sticks\"");
}

TEST_F(LiveRooms, UpgradesFromAForeignOriginAreRefused) {
  options_.allow_origins = {"https://lab.example.org"};
  start();
  const std::string own = "http://127.0.0.1:" + std::to_string(server_->port());
  EXPECT_THROW(connect("/muse/lab", "http://evil.example"), boost::system::system_error);
  EXPECT_THROW(connect("/muse/lab", "http://127.0.0.1:1"), boost::system::system_error);
  auto c = connect("/muse/lab", own);
  c->until_welcome();
  auto d = connect("/muse/lab", "https://lab.example.org");
  d->until_welcome();
}

TEST_F(LiveRooms, AMemberThatReconnectsResumesFromItsLastChange) {
  start();
  auto a = join("lab", "?client=pageA");
  auto b = join("lab", "?client=pageB");
  a->send_text("style\n\"sticks\"");
  EXPECT_EQ(a->next_change(), "T:members\n2");
  EXPECT_EQ(b->next(), "T:style\n\"sticks\"");
  std::string epoch = a->welcome["epoch"];
  a->ws.next_layer().close();  // the connection is lost
  EXPECT_EQ(b->next(), "T:members\n1");
  b->send_text("highlight\n4");
  std::vector<std::string> missed;
  auto back = join("lab", "?client=pageA&epoch=" + epoch + "&since=1", &missed);
  EXPECT_EQ(missed, std::vector<std::string>{"T:highlight\n4"});
  EXPECT_EQ(back->welcome["resumed"], true);
  EXPECT_EQ(back->welcome["seq"], 2);
  // With another epoch (the room was forgotten, or the server restarted): a snapshot.
  std::vector<std::string> snapshot;
  auto fresh = join("lab", "?client=pageC&epoch=0000&since=1", &snapshot);
  EXPECT_EQ(fresh->welcome["resumed"], false);
  EXPECT_EQ(snapshot,
            std::vector<std::string>{"T:state\n[\"style\\n\\\"sticks\\\"\",\"highlight\\n4\"]"});
}

TEST_F(LiveRooms, MembersHaveNamesAndColoursAndPassPointersWithoutKeepingThem) {
  options_.muse.ephemeral_per_second = 1;
  options_.muse.ephemeral_burst = 5;
  options_.muse.room.max_text_bytes = 4096;
  start();
  auto a = join("lab", "?name=Ann%20Lee&color=%23E6194B");
  const std::string ann = a->welcome["you"];
  auto roster = [](wstest::WsClient& c) {
    std::string f = c.next();
    EXPECT_TRUE(f.starts_with("T:roster\n")) << f;
    return Json::parse(f.substr(9));
  };
  EXPECT_EQ(roster(*a),
            Json::parse(R"([{"id":")" + ann + R"(","name":"Ann Lee","color":"#e6194b"}])"));
  auto b = join("lab", "?name=Bob+B%2B&color=3cb44b");
  const std::string bob = b->welcome["you"];
  EXPECT_NE(ann, bob);
  const Json both = Json::parse(R"([{"id":")" + ann + R"(","name":"Ann Lee","color":"#e6194b"},)" +
                                R"({"id":")" + bob + R"(","name":"Bob B+","color":"#3cb44b"}])");
  EXPECT_EQ(roster(*b), both);
  EXPECT_EQ(a->next(), "T:members\n2");
  EXPECT_EQ(roster(*a), both);
  // A page that gives no name is listed without one, and is sent no roster.
  auto c = join("lab");
  EXPECT_EQ(a->next(), "T:members\n3");
  EXPECT_EQ(roster(*a)[2]["name"], "");

  // A pointer goes to the others with the sender's id, unnumbered and unanswered.
  a->send_text("pointer\n{\"atom\":7}");
  EXPECT_EQ(b->next_change(), "T:members\n3");
  EXPECT_TRUE(b->next().starts_with("T:roster\n"));
  EXPECT_EQ(b->next(), "T:pointer\n" + ann + "\n{\"atom\":7}");
  EXPECT_EQ(c->next(), "T:pointer\n" + ann + "\n{\"atom\":7}");
  a->send_text("style\n\"sticks\"");
  EXPECT_EQ(a->next(), "T:ack\n1");
  EXPECT_EQ(b->next(), "T:style\n\"sticks\"");
  std::vector<std::string> snapshot;
  auto d = join("lab", "", &snapshot);
  EXPECT_EQ(snapshot.back(), "T:state\n[\"style\\n\\\"sticks\\\"\"]");

  a->send_text("camera\n" + std::string(1100, '1'));
  std::string f = a->next_change();
  while (f.starts_with("T:members\n") || f.starts_with("T:roster\n")) f = a->next_change();
  EXPECT_NE(f.find("value is at most 1024 bytes"), std::string::npos) << f.substr(0, 300);

  // Past their own bucket, pointers are dropped; changes are not held up by them.
  for (int i = 0; i < 40; ++i) a->send_text("pointer\n" + std::to_string(i));
  a->send_text("style\n\"lines\"");
  int pointers = 0;
  for (;;) {
    std::string f = b->next();
    if (f == "T:style\n\"lines\"") break;
    if (f.starts_with("T:pointer\n")) ++pointers;
  }
  EXPECT_GE(pointers, 3);  // the burst left after the first pointer and the camera
  EXPECT_LT(pointers, 40);

  // Names and colours are checked when a page joins.
  auto bad = connect("/muse/lab?name=%01x");
  EXPECT_NE(bad->refusal().find("a member's name has a control character"), std::string::npos);
  bad = connect("/muse/lab?name=" + std::string(65, 'n'));
  EXPECT_NE(bad->refusal().find("at most 64 bytes"), std::string::npos);
  bad = connect("/muse/lab?name=Al&color=red");
  EXPECT_NE(bad->refusal().find("colour is #rrggbb"), std::string::npos);
}

TEST_F(LiveRooms, AnUpgradeOutsideMuseIsRefused) {
  start();
  EXPECT_THROW(connect("/muse/../etc"), boost::system::system_error);
}

// Not a speed target (those live in benchmarks): a gross bound that Nagle's algorithm would
// fail. Two frames go out back to back to b, and two acks to a; with Nagle the second of each
// pair waits for the peer's (delayed) TCP acknowledgement of the first, tens of milliseconds.
// The time until all four have come is printed.
TEST_F(LiveRooms, FramesGoOutAtOnce) {
  options_.muse.frames_per_second = 1e6;
  options_.muse.frame_burst = 1e6;
  start();
  auto a = join("lat");
  auto b = join("lat");
  EXPECT_EQ(a->next(), "T:members\n2");
  for (Client* c : {a.get(), b.get()}) c->ws.next_layer().set_option(tcp::no_delay(true));
  std::vector<double> ms;
  for (int i = 0; i < 200; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    a->send_text("highlight\n" + std::to_string(2 * i));
    a->send_text("highlight\n" + std::to_string(2 * i + 1));
    EXPECT_EQ(b->next(), "T:highlight\n" + std::to_string(2 * i));
    EXPECT_EQ(b->next(), "T:highlight\n" + std::to_string(2 * i + 1));
    EXPECT_TRUE(a->next().starts_with("T:ack\n"));
    EXPECT_TRUE(a->next().starts_with("T:ack\n"));
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::cout << "two frames a->server->b and their acks: p50 " << ms[ms.size() / 2] << " ms, p99 "
            << ms[ms.size() * 99 / 100] << " ms\n";
  EXPECT_LT(ms[ms.size() / 2], 5.0);
}

}  // namespace
}  // namespace sx3d::muse
