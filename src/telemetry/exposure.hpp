#pragma once
// The bind rule of every telemetry server: loopback needs nothing; any other address is
// reachable from other machines and needs a token of at least kMinTokenLength characters.
//
// Inputs : the --bind address text and the --token ("" when none was given).
// Output : "" when the combination is allowed, else the usage error to print (the programs exit
//          with their usage code: armbench 1, armbench-rt 2).
#include <cstddef>
#include <string>

namespace armbench::telemetry {

inline constexpr std::size_t kMinTokenLength = 16;

std::string exposure_error(const std::string& bind, const std::string& token);

}  // namespace armbench::telemetry
