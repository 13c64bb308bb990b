#include <arpa/inet.h>

#include <cctype>
#include <cstdlib>

#include "pdr_driver/transport.h"

namespace pdr_driver {

const char* const kWitmotionBleNotifyUuid = "0000ffe4-0000-1000-8000-00805f9a34fb";
const char* const kWitmotionBleWriteUuid = "0000ffe9-0000-1000-8000-00805f9a34fb";

namespace {

bool parseInt(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = std::atoi(s.c_str());
  return true;
}

// The key=value items of a URL's query (after '?', separated by '&'), in order; stops at the
// first item `fn` refuses.
template <typename Fn>
bool forEachOption(std::string query, Fn fn) {
  while (!query.empty()) {
    const auto amp = query.find('&');
    const std::string item = query.substr(0, amp);
    query = amp == std::string::npos ? "" : query.substr(amp + 1);
    const auto eq = item.find('=');
    if (!fn(item.substr(0, eq), eq == std::string::npos ? "" : item.substr(eq + 1))) return false;
  }
  return true;
}

// A 128-bit UUID in its 8-4-4-4-12 hexadecimal form (either case).
bool isUuid128(const std::string& s) {
  if (s.size() != 36) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i == 8 || i == 13 || i == 18 || i == 23) {
      if (s[i] != '-') return false;
    } else if (!std::isxdigit(static_cast<unsigned char>(s[i]))) {
      return false;
    }
  }
  return true;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isMac(const std::string& s) {
  if (s.size() != 17) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i % 3 == 2) {
      if (s[i] != ':') return false;
    } else if (!std::isxdigit(static_cast<unsigned char>(s[i]))) {
      return false;
    }
  }
  return true;
}

// host:port or [ipv6]:port of a tcp:// or udp:// URL (the scheme names the error's examples).
bool splitHostPort(const std::string& rest, const std::string& scheme, const std::string& where,
                   std::string& host, int& port_number, std::string& error) {
  std::string port;
  if (!rest.empty() && rest[0] == '[') {
    const auto close = rest.find(']');
    if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':') {
      error = where + "IPv6 form is " + scheme + "://[address]:port";
      return false;
    }
    host = rest.substr(1, close - 1);
    port = rest.substr(close + 2);
  } else {
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos) {
      error = where + "missing port: " + scheme + (scheme == "udp" ? "://:port" : "://host:port");
      return false;
    }
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  if (!port.empty() && port.back() == '/') port.pop_back();
  if (!parseInt(port, port_number) || port_number < 1 || port_number > 65535) {
    error = where + (scheme == "udp" ? "UDP" : "TCP") + " port '" + port + "' is not in 1..65535";
    return false;
  }
  return true;
}

}  // namespace

bool isSupportedBaud(int baud) {
  static const int kRates[] = {1200,   2400,   4800,   9600,   19200,  38400,   57600,   115200,
                               230400, 460800, 500000, 576000, 921600, 1000000, 1500000, 2000000};
  for (int r : kRates)
    if (r == baud) return true;
  return false;
}

std::string PortSpec::describe() const {
  switch (kind) {
    case Kind::kTty:
      return "serial://" + path + "?baud=" + std::to_string(baud);
    case Kind::kRfcomm:
      return "rfcomm://" + address + "/" + std::to_string(channel);
    case Kind::kBle:
      return "ble://" + address + "?notify=" + notify_uuid +
             (write_uuid == kWitmotionBleWriteUuid ? "" : "&write=" + write_uuid) +
             (adapter.empty() ? "" : "&adapter=" + adapter);
    case Kind::kTcp:
      return "tcp://" + host + ":" + std::to_string(tcp_port);
    case Kind::kUdp:
      return "udp://" + (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
             std::to_string(tcp_port);
  }
  return "?";
}

bool parsePortUrl(const std::string& url, PortSpec& spec, std::string& error) {
  const std::string where = "port '" + url + "': ";
  spec = PortSpec();
  if (url.empty()) {
    error =
        "port is empty (give a device path, serial://, rfcomm://, ble://, tcp:// or udp:// URL)";
    return false;
  }
  if (url[0] == '/') {
    spec.kind = PortSpec::Kind::kTty;
    spec.path = url;
    return true;
  }
  const auto sep = url.find("://");
  if (sep == std::string::npos) {
    error =
        where +
        "neither an absolute device path nor a URL (serial://, rfcomm://, ble://, tcp://, udp://)";
    return false;
  }
  const std::string scheme = url.substr(0, sep), rest = url.substr(sep + 3);
  if (scheme == "serial") {
    spec.kind = PortSpec::Kind::kTty;
    const auto q = rest.find('?');
    spec.path = rest.substr(0, q);
    if (spec.path.empty() || spec.path[0] != '/') {
      error = where + "serial:// needs an absolute device path, e.g. serial:///dev/rfcomm0";
      return false;
    }
    if (q != std::string::npos) {
      const bool ok =
          forEachOption(rest.substr(q + 1), [&](const std::string& key, const std::string& value) {
            if (key != "baud") {
              error = where + "unknown option '" + key + "' (only baud=...)";
              return false;
            }
            if (!parseInt(value, spec.baud) || !isSupportedBaud(spec.baud)) {
              error = where + "baud '" + value +
                      "' is not a supported rate (1200..2000000, e.g. 9600, 115200, 921600)";
              return false;
            }
            return true;
          });
      if (!ok) return false;
    }
    return true;
  }
  if (scheme == "rfcomm") {
    spec.kind = PortSpec::Kind::kRfcomm;
    const auto slash = rest.find('/');
    spec.address = rest.substr(0, slash);
    if (!isMac(spec.address)) {
      error = where + "'" + spec.address + "' is not a Bluetooth address AA:BB:CC:DD:EE:FF";
      return false;
    }
    if (slash == std::string::npos) {
      error = where + "missing RFCOMM channel: add /<channel> (serial modules use /1)";
      return false;
    }
    const std::string ch = rest.substr(slash + 1);
    if (!parseInt(ch, spec.channel) || spec.channel < 1 || spec.channel > 30) {
      error = where + "RFCOMM channel '" + ch + "' is not in 1..30";
      return false;
    }
    return true;
  }
  if (scheme == "ble") {
    spec.kind = PortSpec::Kind::kBle;
    const auto q = rest.find('?');
    spec.address = rest.substr(0, q);
    if (!isMac(spec.address)) {
      error = where + "'" + spec.address + "' is not a Bluetooth address AA:BB:CC:DD:EE:FF";
      return false;
    }
    if (q == std::string::npos) return true;
    return forEachOption(rest.substr(q + 1), [&](const std::string& key, const std::string& value) {
      if (key == "notify" || key == "write") {
        if (!isUuid128(value)) {
          error = where + key + " '" + value +
                  "' is not a 128-bit UUID (8-4-4-4-12 hex digits, e.g. " +
                  (key == "notify" ? kWitmotionBleNotifyUuid : kWitmotionBleWriteUuid) + ")";
          return false;
        }
        (key == "notify" ? spec.notify_uuid : spec.write_uuid) = lower(value);
      } else if (key == "adapter") {
        if (value.empty() || value.find('/') != std::string::npos) {
          error = where + "adapter '" + value + "' is not an adapter name such as hci0";
          return false;
        }
        spec.adapter = value;
      } else {
        error = where + "unknown option '" + key +
                "' (ble:// takes notify=UUID, write=UUID and adapter=hciN)";
        return false;
      }
      return true;
    });
  }
  if (scheme == "tcp") {
    spec.kind = PortSpec::Kind::kTcp;
    std::string host;
    if (!splitHostPort(rest, scheme, where, host, spec.tcp_port, error)) return false;
    if (host.empty()) {
      error = where + "missing host: tcp://host:port";
      return false;
    }
    spec.host = host;
    return true;
  }
  if (scheme == "udp") {
    spec.kind = PortSpec::Kind::kUdp;
    if (!splitHostPort(rest, scheme, where, spec.host, spec.tcp_port, error)) return false;
    in_addr v4;
    in6_addr v6;
    if (!spec.host.empty() && ::inet_pton(AF_INET, spec.host.c_str(), &v4) != 1 &&
        ::inet_pton(AF_INET6, spec.host.c_str(), &v6) != 1) {
      error = where + "'" + spec.host +
              "' is not a local IP address (udp:// listens: udp://:port for every address, "
              "udp://0.0.0.0:port, udp://[::]:port)";
      return false;
    }
    return true;
  }
  error = where + "unknown scheme '" + scheme +
          "' (use a device path, serial://, rfcomm://, ble://, tcp:// or udp://)";
  return false;
}

}  // namespace pdr_driver
