#pragma once
// Where a command's last words put the robot, beyond what the network reads: a door ("go to the
// door between the red and the yellow room", "push the chair to the door of the green room"),
// or the room it delivered a block to ("... and wait there"). The paper's corpus has no door
// goals and never asks the robot to stay with the chair, so the network never reads either;
// outside the corpus's layout the grounder reads them from the words and the world.

#include <string>
#include <vector>

#include "strata/grounder.hpp"
#include "strata_lifted/lifted_grounder.hpp"
#include "strata_lifted/mentions.hpp"
#include "strata_lifted/world_context.hpp"

namespace strata::lifted {

/// door_destination() when the text ends in a door between rooms no door of the world joins.
inline constexpr int kNoSuchDoor = -2;

/// The door (index into the world's doors) that `lifted`'s last words name as the destination,
/// -1 when they do not end in one, kNoSuchDoor when no door joins the rooms they name. The door
/// phrase must follow a word of destination ("to", "at", "in", ...) and end the text, its rooms
/// (the doors' rooms by colour, "of", "between", "joining" ...) naming one door best: the door
/// joining most of them, then one of the robot's room, then the nearest to the robot.
int door_destination(const LiftedText& lifted, const WorldContext& context,
                     const GroundingWorld& world);

/// "no door between the red and blue rooms here; doors: red-green, green-blue" for a text
/// door_destination() gives kNoSuchDoor.
std::string describe_missing_door(const LiftedText& lifted, const WorldContext& context,
                                  const WorldMap& map);

/// The rooms a text names only as places to pass ("via the green room", "through the red room",
/// "by way of ...") while it names another room as where to go ("to", "into", "towards" ...):
/// "go to the red room via the green room" is not about being in the green room. Empty when the
/// text names no such pair. The corpus tells most routes in the order they are driven ("through
/// the red room into the blue room"), so the network reads the last room named as the goal.
std::vector<int> rooms_passed_through(const LiftedText& lifted);

/// "bring the basket to me", "come with me", "come here": a destination only the speaker
/// knows. The refusal says so and what the robot can be sent to; empty when the text names no
/// such place.
std::string speaker_destination_refusal(const std::vector<std::string>& words, const WorldMap& map);

/// Outside the corpus's layout, goals the grammar has no words for, read as the nearest goal it
/// has, in a text that names no room or door: "go to the basket" / "go near the chair" (the robot
/// in the room that object is in: the grammar's robot goals are rooms and doors), "bring the
/// chair next to the basket" (the chair in the basket's room) and "bring the basket here" /
/// "... back here" (the object in `agent_room`, the robot's room, as the corpus means "here";
/// -1 = not known). `block_rooms` = rooms_of_blocks(). The readings' mass goes to that goal at
/// L2; unchanged when the text is not of one of these forms.
void read_object_and_here_destinations(const LiftedText& lifted,
                                       const std::vector<std::string>& words,
                                       const std::vector<int>& block_rooms, int agent_room,
                                       const WorldMap& map, std::vector<LiftedReading>* scored);

/// Whether every object the text names is only a landmark on the way ("go past the chair into
/// the green room", "walk around the basket", "avoid the chair") and the text carries nothing:
/// then no block moves. The network, which saw objects named almost only to be moved, moved them.
bool names_objects_only_as_landmarks(const LiftedText& lifted,
                                     const std::vector<std::string>& words);

/// Outside the corpus's layout, the destinations the network cannot read, applied to a text's
/// readings: a door destination (`door` = door_destination() of the text, used when >= 0) at
/// L1, the mass of readings that move a block going to that block in the door and the rest to
/// the robot in it; then "... and wait there" / "... and stay with it", where each reading that
/// moves only a block also puts the robot where the block goes (readings that become one goal
/// are merged). `words` are the text's tokens.
void read_destinations(const LiftedText& lifted, const std::vector<std::string>& words, int door,
                       const WorldMap& map, std::vector<LiftedReading>* scored);

}  // namespace strata::lifted
