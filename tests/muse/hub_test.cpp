// The hub on its own, with fake members whose queues fill when told: joining, numbering,
// resuming, invites, and dropping stalled members after the walk, never inside it (the remote
// crash of issue 14: two members that never read reach their cap, then another leaves).
#include "muse/hub.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>

namespace sx3d::muse {
namespace {

RoomMessage text(std::string s) {
  return {false, std::make_shared<const std::string>(std::move(s))};
}

struct Fake : Member {
  size_t cap = SIZE_MAX;  // frames it takes before it is stalled
  std::vector<std::string> got;
  int drops = 0;
  std::string why;
  bool offer(const RoomMessage& m) override {
    EXPECT_EQ(drops, 0) << "offered a frame after it was dropped";
    if (got.size() >= cap) return false;
    got.push_back(*m.data);
    return true;
  }
  void dropped(std::string_view w) override {
    ++drops;
    why = w;
  }
  // Frames after the last welcome that are neither acks nor members counts.
  std::vector<std::string> changes() const {
    std::vector<std::string> out;
    for (const std::string& f : got)
      if (!f.starts_with("members\n") && !f.starts_with("welcome\n") && !f.starts_with("state\n"))
        out.push_back(f);
    return out;
  }
  nlohmann::json welcome() const {
    for (auto it = got.rbegin(); it != got.rend(); ++it)
      if (it->starts_with("welcome\n")) return nlohmann::json::parse(it->substr(8));
    return nullptr;
  }
};

HubLimits open_limits() {
  HubLimits limits;
  limits.public_rooms = true;
  limits.linger = std::chrono::milliseconds(0);
  return limits;
}

JoinRequest request(std::string invite, std::string epoch = "",
                    std::optional<uint64_t> since = std::nullopt, std::string client = "") {
  JoinRequest r;
  r.invite = std::move(invite);
  r.epoch = std::move(epoch);
  r.since = since;
  r.client = std::move(client);
  return r;
}

std::string ack(size_t seq) {
  std::string out = "ack\n";
  out += std::to_string(seq);
  return out;
}

std::shared_ptr<Fake> join(Hub& hub, const std::string& room, JoinRequest request = {}) {
  auto member = std::make_shared<Fake>();
  EXPECT_EQ(hub.join(room, member, request), "");
  return member;
}

TEST(Hub, TwoStalledMembersThenALeaveDropsThemAfterTheWalk) {
  Hub hub(open_limits());
  auto a = join(hub, "lab"), b = join(hub, "lab"), x = join(hub, "lab");
  auto s1 = join(hub, "lab"), s2 = join(hub, "lab");
  // s1 and s2 never read: their queues are full.
  s1->cap = s1->got.size();
  s2->cap = s2->got.size();
  a->got.clear();
  b->got.clear();
  hub.leave("lab", x.get());
  EXPECT_EQ(s1->drops, 1);
  EXPECT_EQ(s2->drops, 1);
  EXPECT_NE(s1->why.find("fell too far behind"), std::string::npos) << s1->why;
  EXPECT_EQ(hub.member_count("lab"), 2u);
  // The count as it was when x left, then once the stalled had gone.
  EXPECT_EQ(a->got, (std::vector<std::string>{"members\n4", "members\n2"}));
  EXPECT_EQ(b->got, a->got);
  hub.leave("lab", s1.get());  // already out: nothing happens
  hub.leave("lab", a.get());
  hub.leave("lab", b.get());
  EXPECT_EQ(hub.room_count(), 0u);
  EXPECT_EQ(hub.held_bytes(), 0u);
}

TEST(Hub, ABroadcastThatDropsMembersSkipsNoOneAndRepeatsNoOne) {
  Hub hub(open_limits());
  // Stalled members between live ones, so that erasing inside the walk would skip the one after.
  auto a = join(hub, "lab"), s1 = join(hub, "lab"), b = join(hub, "lab");
  auto s2 = join(hub, "lab"), c = join(hub, "lab"), s3 = join(hub, "lab");
  for (auto* s : {s1.get(), s2.get(), s3.get()}) s->cap = s->got.size();
  for (auto* m : {a.get(), b.get(), c.get()}) m->got.clear();
  ASSERT_EQ(hub.relay("lab", a.get(), text("style\n\"spacefill\"")), "");
  for (auto* s : {s1.get(), s2.get(), s3.get()}) EXPECT_EQ(s->drops, 1);
  EXPECT_EQ(b->got, (std::vector<std::string>{"style\n\"spacefill\"", "members\n3"}));
  EXPECT_EQ(c->got, b->got);
  EXPECT_EQ(a->got, (std::vector<std::string>{"ack\n1", "members\n3"}));
  // The sender itself may be the one that stalls (on its ack): the others still get it once.
  a->cap = a->got.size();
  b->got.clear();
  c->got.clear();
  ASSERT_EQ(hub.relay("lab", a.get(), text("style\n\"sticks\"")), "");
  EXPECT_EQ(a->drops, 1);
  EXPECT_EQ(b->got, (std::vector<std::string>{"style\n\"sticks\"", "members\n2"}));
  EXPECT_EQ(c->got, b->got);
  EXPECT_NE(hub.relay("lab", a.get(), text("style\n\"x\"")), "");  // no longer in the room
}

TEST(Hub, AStallThatEmptiesTheRoomForgetsIt) {
  Hub hub(open_limits());
  auto a = join(hub, "lab"), s = join(hub, "lab");
  s->cap = s->got.size();
  a->cap = a->got.size() + 1;  // takes the ack, stalls on the count that follows
  ASSERT_EQ(hub.relay("lab", a.get(), text("style\n\"sticks\"")), "");
  EXPECT_EQ(s->drops, 1);
  EXPECT_EQ(a->drops, 1);
  EXPECT_EQ(hub.room_count(), 0u);
}

// Members come and go, relay, and stall at random. Every member that was never dropped got,
// after its welcome, exactly the changes made since it joined, in order, each once: the others'
// frames as they were sent and an ack with the number of each of its own.
TEST(Hub, RandomStallsNeverSkipReorderOrRepeatAChange) {
  std::mt19937 random(14);
  HubLimits limits = open_limits();
  limits.linger = std::chrono::hours(1);  // one room instance, one numbering, all along
  for (int round = 0; round < 50; ++round) {
    Hub hub(limits);
    struct Seat {
      std::shared_ptr<Fake> member;
      size_t joined_at;  // index into changes when it joined
      bool in = true;
    };
    std::vector<Seat> seats;
    std::vector<std::pair<std::string, const Member*>> changes;  // frame, sender
    for (int step = 0; step < 300; ++step) {
      int action = int(random() % 10);
      std::vector<size_t> in;
      for (size_t i = 0; i < seats.size(); ++i)
        if (seats[i].in && seats[i].member->drops == 0) in.push_back(i);
      if (action < 2 || in.empty()) {
        auto member = std::make_shared<Fake>();
        if (random() % 4 == 0) member->cap = 3 + random() % 40;
        std::string why = hub.join("r", member, {});
        ASSERT_EQ(why, "");
        seats.push_back({member, changes.size()});
      } else if (action < 3) {
        Seat& seat = seats[in[random() % in.size()]];
        hub.leave("r", seat.member.get());
        seat.in = false;
      } else {
        Seat& seat = seats[in[random() % in.size()]];
        std::string frame = "n";
        frame += std::to_string(random() % 5);
        frame += '\n';
        frame += std::to_string(step);
        ASSERT_EQ(hub.relay("r", seat.member.get(), text(frame)), "");
        changes.emplace_back(frame, seat.member.get());
      }
    }
    size_t live = 0;
    for (const Seat& seat : seats) {
      if (seat.member->drops > 0) {
        EXPECT_EQ(seat.member->drops, 1);
        continue;
      }
      if (seat.in) ++live;
      std::vector<std::string> expected;
      std::vector<std::string> got = seat.member->changes();
      for (size_t i = seat.joined_at; i < changes.size() && expected.size() < got.size(); ++i)
        expected.push_back(changes[i].second == seat.member.get() ? ack(i + 1) : changes[i].first);
      ASSERT_EQ(got, expected) << "round " << round;
      if (seat.in) {
        EXPECT_EQ(got.size(), changes.size() - seat.joined_at);
      }
    }
    EXPECT_EQ(hub.member_count("r"), live);
  }
}

TEST(Hub, ANewcomerGetsOneCompactSnapshotThenWelcomeThenMembers) {
  HubLimits limits = open_limits();
  limits.max_queued_frames = 8;  // far fewer than the room's changes
  Hub hub(limits);
  auto a = join(hub, "lab");
  ASSERT_EQ(hub.relay("lab", a.get(), {true, std::make_shared<const std::string>("m.cml\n<cml/>")}),
            "");
  for (int i = 0; i < 100; ++i)
    ASSERT_EQ(hub.relay("lab", a.get(),
                        text("edit\n{\"op\":\"move\",\"atom\":" + std::to_string(i) + "}")),
              "");
  ASSERT_EQ(hub.relay("lab", a.get(), text("style\n\"sticks\"")), "");
  a->got.clear();  // a reads what it was sent
  auto b = join(hub, "lab");
  ASSERT_EQ(b->got.size(), 4u);
  EXPECT_EQ(b->got[0], "m.cml\n<cml/>");
  ASSERT_TRUE(b->got[1].starts_with("state\n"));
  auto state = nlohmann::json::parse(b->got[1].substr(6));
  ASSERT_EQ(state.size(), 101u);
  EXPECT_EQ(state[0], "edit\n{\"op\":\"move\",\"atom\":0}");
  EXPECT_EQ(state[100], "style\n\"sticks\"");
  EXPECT_EQ(b->welcome()["seq"], 102);
  EXPECT_EQ(b->welcome()["resumed"], false);
  EXPECT_EQ(b->got[3], "members\n2");
  EXPECT_EQ(b->drops, 0);
}

TEST(Hub, AMemberComingBackGetsWhatItMissedOrASnapshot) {
  HubLimits limits = open_limits();
  limits.resume_frames = 5;
  Hub hub(limits);
  auto a = join(hub, "lab", request("", "", std::nullopt, "pageA"));
  auto b = join(hub, "lab", request("", "", std::nullopt, "pageB"));
  ASSERT_EQ(hub.relay("lab", a.get(), text("style\n\"sticks\"")), "");
  const auto left = a->welcome();
  const uint64_t seen = 1;                                         // a has ack 1
  ASSERT_EQ(hub.relay("lab", a.get(), text("highlight\n3")), "");  // its ack was lost
  hub.leave("lab", a.get());
  ASSERT_EQ(hub.relay("lab", b.get(), text("style\n\"spacefill\"")), "");
  auto back = join(hub, "lab", request("", left["epoch"], seen, "pageA"));
  // Its own change comes back as an ack (so it knows the room has it), b's as it was sent.
  EXPECT_EQ(back->got, (std::vector<std::string>{"ack\n2", "style\n\"spacefill\"", back->got[2],
                                                 "members\n2"}));
  EXPECT_EQ(back->welcome()["resumed"], true);
  EXPECT_EQ(back->welcome()["seq"], 3);
  hub.leave("lab", back.get());
  // Too far behind: a snapshot.
  for (int i = 0; i < 6; ++i)
    ASSERT_EQ(hub.relay("lab", b.get(), text("k" + std::to_string(i) + "\n1")), "");
  auto late = join(hub, "lab", request("", left["epoch"], 3, "pageA"));
  EXPECT_EQ(late->welcome()["resumed"], false);
  EXPECT_TRUE(late->got[0].starts_with("state\n"));
  // Another instance of the room (the server restarted, or it was forgotten): a snapshot.
  auto other = join(hub, "lab", request("", "0123", 9, "pageA"));
  EXPECT_EQ(other->welcome()["resumed"], false);
}

TEST(Hub, PrivateRoomsNeedTheirInvite) {
  HubLimits limits;
  limits.linger = std::chrono::milliseconds(0);
  Hub hub(limits);
  auto a = join(hub, "lab");
  std::string invite = a->welcome()["invite"];
  EXPECT_TRUE(valid_invite(invite)) << invite;
  auto stranger = std::make_shared<Fake>();
  std::string why = hub.join("lab", stranger, {});
  EXPECT_NE(why.find("private"), std::string::npos) << why;
  why = hub.join("lab", stranger, request(std::string(32, '0')));
  EXPECT_NE(why.find("does not open"), std::string::npos) << why;
  EXPECT_TRUE(stranger->got.empty());  // refused newcomers get nothing and are no members
  EXPECT_EQ(hub.member_count("lab"), 1u);
  EXPECT_NE(hub.relay("lab", stranger.get(), text("style\n\"x\"")), "");
  EXPECT_EQ(a->changes(), std::vector<std::string>{});
  auto friend_ = join(hub, "lab", request(invite));
  EXPECT_EQ(friend_->welcome()["invite"], invite);
  EXPECT_EQ(hub.member_count("lab"), 2u);
  // Another room has another invite.
  auto other = join(hub, "other");
  EXPECT_NE(other->welcome()["invite"], invite);
  // A room the server does not have takes the invite a page brings (a restart).
  hub.leave("lab", a.get());
  hub.leave("lab", friend_.get());
  auto back = join(hub, "lab", request(invite));
  EXPECT_EQ(back->welcome()["invite"], invite);
}

TEST(Hub, TokensAreRandomAndComparedWhole) {
  std::string a = random_hex(16), b = random_hex(16);
  EXPECT_EQ(a.size(), 32u);
  EXPECT_NE(a, b);
  EXPECT_TRUE(same_token(a, a));
  EXPECT_FALSE(same_token(a, b));
  std::string last = a;
  last.back() = last.back() == '0' ? '1' : '0';
  EXPECT_FALSE(same_token(a, last));
  EXPECT_FALSE(same_token(a, a.substr(0, 31)));
  EXPECT_FALSE(valid_invite("xyz"));
  EXPECT_FALSE(valid_invite(std::string(32, 'G')));
}

TEST(Hub, TheServerBoundCoversEveryRoom) {
  HubLimits limits = open_limits();
  limits.max_server_bytes = 1000;
  Hub hub(limits);
  auto a = join(hub, "one"), b = join(hub, "two");
  RoomMessage big{true, std::make_shared<const std::string>("m.pdb\n" + std::string(600, 'x'))};
  ASSERT_EQ(hub.relay("one", a.get(), big), "");
  std::string why = hub.relay("two", b.get(), big);
  EXPECT_NE(why.find("the server is holding as much as it may"), std::string::npos) << why;
  EXPECT_FALSE(hub.take_reading(500));
  EXPECT_TRUE(hub.take_reading(300));
  hub.release_reading(300);
  hub.leave("one", a.get());  // room one goes, and its bytes with it
  EXPECT_EQ(hub.relay("two", b.get(), big), "");
}

TEST(Hub, AnEmptyRoomLingersForItsMembersToComeBack) {
  HubLimits limits = open_limits();
  limits.linger = std::chrono::seconds(10);
  Hub hub(limits);
  auto t0 = Clock::now();
  auto a = join(hub, "lab");
  ASSERT_EQ(hub.relay("lab", a.get(), text("style\n\"sticks\""), t0), "");
  hub.leave("lab", a.get(), t0);
  hub.sweep(t0 + std::chrono::seconds(5));
  EXPECT_EQ(hub.room_count(), 1u);
  EXPECT_EQ(hub.last_change("lab"), 1u);
  hub.sweep(t0 + std::chrono::seconds(11));
  EXPECT_EQ(hub.room_count(), 0u);
}

TEST(Hub, ARoomWithAPasswordTakesOnlyWhoKnowsIt) {
  // Records are salted: the same password twice gives two records, each matching it only.
  const std::string r1 = password_record("s3cret"), r2 = password_record("s3cret");
  EXPECT_NE(r1, r2);
  EXPECT_TRUE(valid_password_record(r1));
  EXPECT_EQ(r1.find("s3cret"), std::string::npos);
  EXPECT_TRUE(password_matches(r1, "s3cret"));
  EXPECT_TRUE(password_matches(r2, "s3cret"));
  EXPECT_FALSE(password_matches(r1, "s3cre"));
  EXPECT_FALSE(password_matches(r1, "s3cret "));
  EXPECT_FALSE(password_matches("not a record", "s3cret"));

  // In a public room (a classroom), the password is what keeps a room name from whoever
  // comes first: the opener sets it, everyone after needs it.
  Hub hub(open_limits());
  JoinRequest opener;
  opener.password = "s3cret";
  auto a = join(hub, "lab", opener);
  auto b = std::make_shared<Fake>();
  EXPECT_EQ(hub.join("lab", b, {}),
            "room lab has a password: join it with the password its members know");
  JoinRequest wrong;
  wrong.password = "guess";
  std::string why = hub.join("lab", b, wrong);
  EXPECT_EQ(why, "the password does not open room lab: ask its members for it");
  EXPECT_EQ(why.find("guess"), std::string::npos);
  EXPECT_TRUE(b->got.empty());
  EXPECT_EQ(hub.join("lab", b, opener), "");
  EXPECT_EQ(hub.member_count("lab"), 2u);
}

// A store shared by "servers" (hubs) in one test: it numbers what is appended, and answers
// only when run() is called, as a real store answers later.
struct FakeStore : SharedStore {
  struct Shared {
    std::vector<SharedChange> log;
    std::vector<FakeStore*> stores;
    std::string epoch;
  };
  FakeStore(Shared& shared, std::string id) : shared(shared), id(std::move(id)) {
    shared.stores.push_back(this);
  }
  Shared& shared;
  std::string id;
  std::vector<std::function<void()>> due;
  const std::string& server_id() const override { return id; }
  void open(const std::string&, const std::string& invite, const std::string& password,
            const std::string& epoch, std::function<void(SharedRoomState&&)> done) override {
    due.push_back([this, invite, password, epoch, done] {
      SharedRoomState state;
      if (shared.epoch.empty()) shared.epoch = epoch;  // the first to open the room sets it
      state.invite = invite;
      state.password = password;
      state.epoch = shared.epoch;
      state.changes = shared.log;
      done(std::move(state));
    });
  }
  void close(const std::string&) override {}
  void append(const std::string& name, uint64_t member, const std::string& client,
              const RoomMessage& message) override {
    SharedChange c{shared.log.size() + 1, id, member, client, message};
    shared.log.push_back(c);
    for (FakeStore* s : shared.stores)
      s->due.push_back([s, name, seq = c.seq] { s->on_change(name, seq); });
  }
  void fetch(const std::string&, uint64_t after,
             std::function<void(std::vector<SharedChange>&&, bool)> done) override {
    due.push_back([this, after, done] {
      std::vector<SharedChange> out(shared.log.begin() + std::ptrdiff_t(after), shared.log.end());
      done(std::move(out), false);
    });
  }
  void checkpoint(const std::string&, uint64_t, const std::vector<RoomMessage>&) override {}
  void members(const std::string&, const std::vector<Presence>&) override {}
  void ephemeral(const std::string&, const std::string&) override {}
  void keep(const std::vector<std::string>&) override {}
  // Answers everything due, on every store, until nothing is.
  void run() {
    for (bool any = true; any;) {
      any = false;
      for (FakeStore* s : shared.stores) {
        auto now = std::move(s->due);
        s->due.clear();
        for (auto& f : now) f();
        any = any || !now.empty();
      }
    }
  }
};

TEST(Hub, SharedRoomsNumberInTheStoresOrderAndKeepEachAnswersOrder) {
  FakeStore::Shared shared;
  FakeStore store_a(shared, "A"), store_b(shared, "B");
  Hub a_hub(open_limits()), b_hub(open_limits());
  a_hub.share_through(&store_a);
  b_hub.share_through(&store_b);
  auto a = join(a_hub, "lab"), b = join(b_hub, "lab");
  EXPECT_TRUE(a->got.empty()) << "admitted before the room was read";
  store_a.run();
  EXPECT_EQ(a->welcome()["epoch"], b->welcome()["epoch"]);

  // A frame on its way through the store, then one the hub refuses: the refusal waits for the
  // first frame's ack; so does a refusal the session makes (too many frames).
  EXPECT_EQ(a_hub.relay("lab", a.get(), text("style\n1")), "");
  EXPECT_EQ(b_hub.relay("lab", b.get(), text("style\n2")), "");
  EXPECT_EQ(a_hub.relay("lab", a.get(), text("no line break")), "");
  EXPECT_TRUE(a_hub.refuse_frame("lab", a.get(), "too many frames"));
  a->got.clear();
  b->got.clear();
  store_a.run();
  ASSERT_EQ(a->got.size(), 4u);
  EXPECT_EQ(a->got[0], ack(1));
  EXPECT_TRUE(a->got[1].starts_with("error\na setting frame is a key")) << a->got[1];
  EXPECT_EQ(a->got[2], "error\ntoo many frames");
  EXPECT_EQ(a->got[3], "style\n2");
  EXPECT_EQ(b->got, (std::vector<std::string>{"style\n1", ack(2)}));
  EXPECT_EQ(a_hub.last_change("lab"), 2u);
  EXPECT_EQ(b_hub.last_change("lab"), 2u);
  // With nothing on its way, a refusal is said at once.
  EXPECT_NE(a_hub.relay("lab", a.get(), text("no line break")), "");

  // A newcomer on a hub that has not seen the room reads it from the store.
  Hub c_hub(open_limits());
  FakeStore store_c(shared, "C");
  c_hub.share_through(&store_c);
  auto c = join(c_hub, "lab");
  store_c.run();
  EXPECT_EQ(c->welcome()["seq"], 2);
  EXPECT_EQ(c->got[0], "state\n[\"style\\n2\"]");
}

}  // namespace
}  // namespace sx3d::muse
