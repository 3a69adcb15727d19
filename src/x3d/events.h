// The X3D event model over a scene (ISO/IEC 19775-1, clause 4.4.8): ROUTEs carry the events
// one node sends to others; time-dependent and event-utility nodes compute new ones. Native
// and driven by the caller's clock, so the page and the tests run it alike.
//
// Rules, as the specification gives them:
//   * an event cascade (one send or one tick) has one timestamp;
//   * each output field sends at most one event per cascade, so routes in a loop end;
//   * an inputOutput field x takes set_x and sends x_changed; an inputOnly field only takes,
//     an outputOnly only sends, an initializeOnly does neither;
//   * a route between fields of different types, or the wrong way, is not made (and said).
// Nodes computed here: TimeSensor; Scalar, Position, Position2D, Color (in HSV), Orientation
// (shortest-arc slerp), Coordinate and Normal interpolators; BooleanFilter, BooleanToggle,
// BooleanTrigger, IntegerSequencer, IntegerTrigger, TimeTrigger. Any other node stores what
// it receives and sends it on (so a Transform, Switch, Material or a shader's field can be
// driven). ROUTEs at the top of the scene are followed, by DEF names of the scene's own scope
// (a prototype body's names are its own); an expanded prototype instance adds its body's
// ROUTEs and its IS connections of event fields (add_instance). Pointer sensors send through
// emit() (render/scene_events.h computes their outputs). A Script's declared inputs are
// queued for whoever runs its code (take_script_events; the page runs ECMAScript in a
// worker), whose outputs come back through emit().
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "x3d/scene.h"

namespace sx3d::x3d {

class EventGraph {
 public:
  // Resolves the scene's ROUTEs (the scene must outlive the graph; nodes are not added).
  explicit EventGraph(Scene& scene);

  // An event from outside (the page, a test) into node.field at time `now` (seconds), then
  // its cascade. field may be the event's name (set_translation) or the field's.
  void send(NodeId node, std::string_view field, const Value& value, double now);
  // Outputs of one node (a pointer sensor: isActive, touchTime ...) in one cascade at `now`.
  // An inputOutput field (PlaneSensor's offset) also keeps the value.
  void emit(NodeId node, const std::vector<std::pair<std::string, Value>>& outputs, double now);
  // Advances the clock to `now`: every TimeSensor sends what it should, in one cascade.
  void tick(double now);
  // Whether a TimeSensor is running, or enabled with a start still ahead of `now`: the
  // page keeps its clock going only then, so a still scene costs no frames.
  bool wants_ticks(double now) const;

  // A route by node ids (checked as the file's ROUTEs are); false, with a message, when it
  // cannot be made.
  bool add_route(NodeId from, std::string_view from_field, NodeId to, std::string_view to_field);
  // The events of an expanded prototype instance: instantiate() copied the body's nodes to
  // first_copy, first_copy + 1, ... in its walk order; the body's ROUTEs join the copies,
  // and each IS connection of an inputOnly, outputOnly or inputOutput field joins the copy's
  // field and the instance's (which relays, as a prototype's interface does). TimeSensors
  // among the copies run. False, with a message, when the copies do not match the body.
  bool add_instance(NodeId instance, NodeId first_copy, size_t copies);

  // The nodes whose fields changed since the last call, each once: what to redraw.
  std::vector<NodeId> take_changed();
  // Routes that could not be made and events that were dropped, in words.
  const std::vector<std::string>& messages() const { return messages_; }
  // How many routes were made.
  size_t route_count() const { return route_count_; }

  // An event that reached a Script's inputOnly or inputOutput field.
  struct ScriptEvent {
    NodeId script;
    std::string field;
    Value value;
    double time;
  };
  std::vector<ScriptEvent> take_script_events() { return std::exchange(script_events_, {}); }
  // The Script nodes that run: the scene's own and those of expanded instances, not a
  // prototype body's.
  std::vector<NodeId> scripts() const;

 private:
  struct Target {
    NodeId node;
    std::string field;
  };
  // field: a name that outlives the cascade (a literal, a route's target, the caller's):
  // an output is made per event, and a name of 16 characters or more costs an allocation.
  struct Output {
    NodeId node;
    std::string_view field;
    Value value;
  };
  struct TimerState {
    bool active = false;
    double cycle_start = 0;
  };

  bool connect(NodeId from, std::string_view from_field, NodeId to, std::string_view to_field,
               const std::string& where, bool relay = false);
  void cascade(std::vector<Output> outputs, double now);
  // What node does with an event on field: outputs it sends in reply go to `out`.
  void receive(NodeId node, const std::string& field, const Value& value, double now,
               std::vector<Output>& out);
  void timer(NodeId node, double now, std::vector<Output>& out);
  const Value& field_value(NodeId node, std::string_view field) const;
  void store(NodeId node, const std::string& field, const Value& value);

  Scene& scene_;
  std::unordered_map<uint64_t, std::vector<Target>> routes_;  // (node, output field) key
  std::vector<std::string> output_names_;                     // field names for the keys
  std::vector<NodeId> timers_;
  std::vector<uint8_t> in_body_;  // per node: a prototype body's own node (not a copy)
  std::unordered_map<NodeId, TimerState> timer_state_;
  std::vector<uint8_t> changed_;
  std::vector<NodeId> changed_list_;
  std::vector<std::string> messages_;
  std::vector<ScriptEvent> script_events_;
  std::unordered_set<uint64_t> sent_;     // the outputs a cascade has sent
  std::vector<NodeId> instance_scripts_;  // Scripts among expanded instances' copies
  size_t route_count_ = 0;

  uint64_t key(NodeId node, std::string_view field);
  bool find_key(NodeId node, std::string_view field, uint64_t& out) const;
  bool routed(NodeId node, std::string_view field) const;  // some route leaves it
};

// The field an event name means on a node: "set_x" and "x_changed" are x's when x is an
// inputOutput field of its type, its declared fields or its prototype's interface;
// otherwise the name itself.
std::string event_field(const Scene& scene, const Node& node, std::string_view event);

// default_value() (scene.h) without a parse each time: a built-in node type's default is
// parsed once, into a cache that lives as long as the program; a declared or interface
// field's is the declaration's.
const Value& default_field_value(const Scene& scene, const Node& node, std::string_view field);

// A Script's ECMAScript code: its sourceCode, or the first url entry that is inline
// ("javascript:", "ecmascript:", "vrmlscript:" or a data: URL). Nullopt when its code is
// only in external files, which are not fetched.
std::optional<std::string> script_source(const Node& script);

}  // namespace sx3d::x3d
