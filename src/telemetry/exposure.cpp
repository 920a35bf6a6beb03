#include "telemetry/exposure.hpp"

#include <boost/asio/ip/address.hpp>

namespace armbench::telemetry {

std::string exposure_error(const std::string& bind, const std::string& token) {
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(bind, ec);
  if (ec) return "--bind '" + bind + "' is not an IP address";
  if (!address.is_loopback() && token.empty())
    return "--bind " + bind + " is reachable from other machines: give --token";
  if (!token.empty() && token.size() < kMinTokenLength)
    return "--token must be at least " + std::to_string(kMinTokenLength) + " characters";
  return "";
}

}  // namespace armbench::telemetry
