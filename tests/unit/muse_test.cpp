// MUSE rooms: the room's rules on their own, then real WebSocket clients (Boost.Beast) against
// the real server on a loopback port: what one member sends the others get, a newcomer gets
// the snapshot, bad frames get an error frame and are not passed on.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <fstream>
#include <thread>

#include "muse/muse_session.h"
#include "muse/room.h"
#include "muse/web_server.h"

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

class LiveRooms : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sx3d-muse-" + std::to_string(::getpid()));
    fs::create_directories(root_);
    std::ofstream(root_ / "index.html") << "<p>hello</p>";
    ServerOptions options;
    options.port = 0;
    options.root = root_;
    options.rooms.max_text_bytes = 1024;
    server_ = std::make_unique<WebServer>(options);
    thread_ = std::thread([this] { server_->run(false); });
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
    fs::remove_all(root_);
  }

  struct Client {
    boost::asio::io_context io;
    websocket::stream<tcp::socket> ws{io};
    // The next frame, as "T:" or "B:" then its bytes.
    std::string next() {
      beast::flat_buffer b;
      ws.read(b);
      return (ws.got_text() ? "T:" : "B:") + beast::buffers_to_string(b.data());
    }
    void send_text(const std::string& s) {
      ws.text(true);
      ws.write(boost::asio::buffer(s));
    }
    void send_binary(const std::string& s) {
      ws.binary(true);
      ws.write(boost::asio::buffer(s));
    }
  };

  // A WebSocket client after its handshake to `target`; throws when the server refuses it.
  std::unique_ptr<Client> connect(const std::string& target) {
    auto c = std::make_unique<Client>();
    c->ws.next_layer().connect({boost::asio::ip::make_address("127.0.0.1"), server_->port()});
    c->ws.handshake("127.0.0.1", target);
    return c;
  }
  std::unique_ptr<Client> join(const std::string& room) { return connect("/muse/" + room); }

  fs::path root_;
  std::unique_ptr<WebServer> server_;
  std::thread thread_;
};

TEST_F(LiveRooms, MembersSeeEachOthersChangesAndNewcomersTheSnapshot) {
  auto a = join("lab");
  EXPECT_EQ(a->next(), "T:members\n1");
  auto b = join("lab");
  EXPECT_EQ(b->next(), "T:members\n2");
  EXPECT_EQ(a->next(), "T:members\n2");

  a->send_binary("caffeine.cml\n<cml/>");
  EXPECT_EQ(b->next(), "B:caffeine.cml\n<cml/>");
  b->send_text("style\n\"spacefill\"");
  EXPECT_EQ(a->next(), "T:style\n\"spacefill\"");

  // A bad frame: only its sender hears of it.
  a->send_text("style has no line break");
  EXPECT_EQ(a->next().substr(0, 8), "T:error\n");
  a->send_text("highlight\n7");
  EXPECT_EQ(b->next(), "T:highlight\n7");  // not the bad frame first

  // Another room hears nothing of this one.
  auto other = join("elsewhere");
  EXPECT_EQ(other->next(), "T:members\n1");

  auto c = join("lab");
  EXPECT_EQ(c->next(), "B:caffeine.cml\n<cml/>");
  EXPECT_EQ(c->next(), "T:style\n\"spacefill\"");
  EXPECT_EQ(c->next(), "T:highlight\n7");
  EXPECT_EQ(c->next(), "T:members\n3");
  EXPECT_EQ(a->next(), "T:members\n3");
  EXPECT_EQ(b->next(), "T:members\n3");

  c->ws.close(websocket::close_code::normal);
  EXPECT_EQ(a->next(), "T:members\n2");
}

TEST_F(LiveRooms, AnOversizedFrameIsRefusedAndTheRoomGoesOn) {
  auto a = join("big");
  EXPECT_EQ(a->next(), "T:members\n1");
  auto b = join("big");
  EXPECT_EQ(b->next(), "T:members\n2");
  EXPECT_EQ(a->next(), "T:members\n2");
  b->send_text("style\n" + std::string(2000, 'x'));  // over max_text_bytes (1024)
  EXPECT_NE(b->next().find("at most 1024 bytes"), std::string::npos);
  b->send_text("style\n\"sticks\"");
  EXPECT_EQ(a->next(), "T:style\n\"sticks\"");
}

TEST_F(LiveRooms, AnUpgradeOutsideMuseIsRefused) {
  EXPECT_THROW(connect("/muse/../etc"), boost::system::system_error);
}

}  // namespace
}  // namespace sx3d::muse
