// The capability's key function, so its type information lives once, in the SDK, and a
// dynamic_cast across plugin libraries finds it.
#include "strata/message_channels.hpp"

namespace strata {

PublishesChannels::~PublishesChannels() = default;

void PublishesChannels::flush_streams() {}

}  // namespace strata
