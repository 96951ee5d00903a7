#pragma once
// A door as where a command sends the robot (or an object): "go to the door between the red and
// the yellow room", "stand in the doorway", "push the chair to the door of the blue room". The
// paper's corpus has no door goals, so the network never reads one; outside the corpus's layout
// the grounder reads such a destination from the words and the world's doors.

#include <string>
#include <vector>

#include "strata/grounder.hpp"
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

}  // namespace strata::lifted
