// BleGattTransport: a GATT characteristic's notifications through BlueZ's D-Bus API
// (org.bluez.Device1, org.bluez.GattCharacteristic1; BlueZ's doc/org.bluez.*.rst), with
// libsystemd's sd-bus as the client.
#include <fcntl.h>
#include <systemd/sd-bus.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "pdr_driver/transport.h"

namespace pdr_driver {
namespace {

// The properties this transport reads, of one interface of one object.
struct Properties {
  std::map<std::string, std::string> strings;  // s and o values
  std::map<std::string, bool> bools;
  std::map<std::string, std::vector<std::string>> lists;  // as values
};
// GetManagedObjects' answer: object path -> interface -> properties.
using ManagedObjects = std::map<std::string, std::map<std::string, Properties>>;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string busError(int rc, const sd_bus_error& e) {
  if (e.name != nullptr) return std::string(e.name) + ": " + (e.message ? e.message : "");
  return std::string("D-Bus: ") + std::strerror(-rc);
}

// Calls sd_bus_error_free however the caller leaves.
struct ErrorGuard {
  sd_bus_error error = SD_BUS_ERROR_NULL;
  ~ErrorGuard() { sd_bus_error_free(&error); }
};
struct MessageGuard {
  sd_bus_message* m = nullptr;
  ~MessageGuard() { sd_bus_message_unref(m); }
};

// One a{sv}: keeps the string, object path, boolean and string-array values, skips the rest.
int readProperties(sd_bus_message* m, Properties& out) {
  int rc = sd_bus_message_enter_container(m, 'a', "{sv}");
  if (rc < 0) return rc;
  while ((rc = sd_bus_message_enter_container(m, 'e', "sv")) > 0) {
    const char* name = nullptr;
    if ((rc = sd_bus_message_read(m, "s", &name)) < 0) return rc;
    const char* contents = nullptr;
    if ((rc = sd_bus_message_peek_type(m, nullptr, &contents)) < 0) return rc;
    const std::string type = contents ? contents : "";
    if (type == "s" || type == "o" || type == "b" || type == "as") {
      if ((rc = sd_bus_message_enter_container(m, 'v', contents)) < 0) return rc;
      if (type == "b") {
        int b = 0;
        if ((rc = sd_bus_message_read(m, "b", &b)) < 0) return rc;
        out.bools[name] = b != 0;
      } else if (type == "as") {
        char** list = nullptr;
        if ((rc = sd_bus_message_read_strv(m, &list)) < 0) return rc;
        std::vector<std::string>& v = out.lists[name];
        for (char** p = list; p && *p; ++p) {
          v.emplace_back(*p);
          std::free(*p);
        }
        std::free(list);
      } else {
        const char* value = nullptr;
        if ((rc = sd_bus_message_read(m, type.c_str(), &value)) < 0) return rc;
        out.strings[name] = value ? value : "";
      }
      if ((rc = sd_bus_message_exit_container(m)) < 0) return rc;
    } else if ((rc = sd_bus_message_skip(m, "v")) < 0) {
      return rc;
    }
    if ((rc = sd_bus_message_exit_container(m)) < 0) return rc;
  }
  if (rc < 0) return rc;
  return sd_bus_message_exit_container(m);
}

bool managedObjects(sd_bus* bus, ManagedObjects& out, std::string& error) {
  ErrorGuard e;
  MessageGuard reply;
  int rc = sd_bus_call_method(bus, "org.bluez", "/", "org.freedesktop.DBus.ObjectManager",
                              "GetManagedObjects", &e.error, &reply.m, "");
  if (rc < 0) {
    error = "BlueZ's objects (org.bluez GetManagedObjects): " + busError(rc, e.error) +
            " (is bluetoothd running?)";
    return false;
  }
  out.clear();
  sd_bus_message* m = reply.m;
  rc = sd_bus_message_enter_container(m, 'a', "{oa{sa{sv}}}");
  while (rc >= 0 && (rc = sd_bus_message_enter_container(m, 'e', "oa{sa{sv}}")) > 0) {
    const char* path = nullptr;
    if ((rc = sd_bus_message_read(m, "o", &path)) < 0) break;
    auto& interfaces = out[path];
    if ((rc = sd_bus_message_enter_container(m, 'a', "{sa{sv}}")) < 0) break;
    while ((rc = sd_bus_message_enter_container(m, 'e', "sa{sv}")) > 0) {
      const char* iface = nullptr;
      if ((rc = sd_bus_message_read(m, "s", &iface)) < 0) break;
      if ((rc = readProperties(m, interfaces[iface])) < 0) break;
      if ((rc = sd_bus_message_exit_container(m)) < 0) break;
    }
    if (rc < 0) break;
    if ((rc = sd_bus_message_exit_container(m)) < 0) break;  // a{sa{sv}}
    if ((rc = sd_bus_message_exit_container(m)) < 0) break;  // the entry
  }
  if (rc < 0) {
    error = std::string("BlueZ's objects: unexpected reply: ") + std::strerror(-rc);
    return false;
  }
  return true;
}

bool deviceProperty(sd_bus* bus, const std::string& path, const char* name, bool& value,
                    std::string& error) {
  ErrorGuard e;
  int b = 0;
  const int rc = sd_bus_get_property_trivial(bus, "org.bluez", path.c_str(), "org.bluez.Device1",
                                             name, &e.error, 'b', &b);
  if (rc < 0) {
    error = path + " " + name + ": " + busError(rc, e.error);
    return false;
  }
  value = b != 0;
  return true;
}

// The object of the device with this address ("" when BlueZ has none), on `adapter` if given.
std::string findDevice(const ManagedObjects& objects, const std::string& address,
                       const std::string& adapter, std::vector<std::string>& others) {
  std::string found;
  for (const auto& [path, interfaces] : objects) {
    const auto dev = interfaces.find("org.bluez.Device1");
    if (dev == interfaces.end()) continue;
    const auto a = dev->second.strings.find("Address");
    const std::string addr = a == dev->second.strings.end() ? "" : a->second;
    const auto parent = dev->second.strings.find("Adapter");
    const bool on_adapter = adapter.empty() || (parent != dev->second.strings.end() &&
                                                parent->second == "/org/bluez/" + adapter);
    if (lower(addr) == lower(address) && on_adapter && found.empty()) {
      found = path;
    } else {
      others.push_back(addr + " (" + path + ")");
    }
  }
  return found;
}

bool waitUntil(double seconds, const std::function<bool(std::string&)>& done, std::string& error) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(seconds * 1e3));
  while (true) {
    error.clear();
    if (done(error)) return true;
    if (!error.empty()) return false;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

// PropertiesChanged (s interface, a{sv} changed, as invalidated) of the characteristic: its
// Value (ay) is the notification, appended to the std::vector<uint8_t> at `values`.
int onCharacteristicChanged(sd_bus_message* m, void* values, sd_bus_error*) {
  const char* iface = nullptr;
  if (sd_bus_message_read(m, "s", &iface) < 0 ||
      std::string(iface) != "org.bluez.GattCharacteristic1")
    return 0;
  if (sd_bus_message_enter_container(m, 'a', "{sv}") < 0) return 0;
  while (sd_bus_message_enter_container(m, 'e', "sv") > 0) {
    const char* name = nullptr;
    if (sd_bus_message_read(m, "s", &name) < 0) return 0;
    if (std::string(name) == "Value" && sd_bus_message_enter_container(m, 'v', "ay") >= 0) {
      const void* data = nullptr;
      size_t size = 0;
      if (sd_bus_message_read_array(m, 'y', &data, &size) >= 0) {
        auto* out = static_cast<std::vector<uint8_t>*>(values);
        const auto* bytes = static_cast<const uint8_t*>(data);
        out->insert(out->end(), bytes, bytes + size);
      }
      sd_bus_message_exit_container(m);
    } else if (sd_bus_message_skip(m, "v") < 0) {
      return 0;
    }
    sd_bus_message_exit_container(m);
  }
  return 0;
}

// PropertiesChanged of the device: Connected false is the link lost (sets the bool at
// `disconnected`).
int onDeviceChanged(sd_bus_message* m, void* disconnected, sd_bus_error*) {
  const char* iface = nullptr;
  if (sd_bus_message_read(m, "s", &iface) < 0 || std::string(iface) != "org.bluez.Device1")
    return 0;
  Properties p;
  if (readProperties(m, p) < 0) return 0;
  const auto c = p.bools.find("Connected");
  if (c != p.bools.end() && !c->second) *static_cast<bool*>(disconnected) = true;
  return 0;
}

}  // namespace

BleGattTransport::BleGattTransport(std::string address, std::string notify_uuid,
                                   std::string adapter, std::string write_uuid,
                                   double connect_timeout)
    : address_(std::move(address)),
      notify_uuid_(lower(std::move(notify_uuid))),
      adapter_(std::move(adapter)),
      write_uuid_(lower(std::move(write_uuid))),
      connect_timeout_(connect_timeout) {}

BleGattTransport::~BleGattTransport() { BleGattTransport::close(); }  // no virtual dispatch here

std::string BleGattTransport::describe() const {
  return "ble " + address_ + " notify " + notify_uuid_ +
         (write_uuid_ == kWitmotionBleWriteUuid ? "" : " write " + write_uuid_);
}

void BleGattTransport::close() {
  Transport::close();
  value_slot_ = sd_bus_slot_unref(value_slot_);
  device_slot_ = sd_bus_slot_unref(device_slot_);
  // Closing the connection ends a StartNotify session too: BlueZ drops a client's sessions when
  // it leaves the bus.
  bus_ = sd_bus_flush_close_unref(bus_);
  subscribed_ = false;
  disconnected_ = false;
  write_path_.clear();
  write_problem_ = "not connected";
  values_.clear();
  values_read_ = 0;
}

bool BleGattTransport::subscribe(const std::string& characteristic, const std::string& device,
                                 std::string& error) {
  int rc = sd_bus_match_signal(bus_, &value_slot_, "org.bluez", characteristic.c_str(),
                               "org.freedesktop.DBus.Properties", "PropertiesChanged",
                               onCharacteristicChanged, &values_);
  if (rc >= 0)
    rc = sd_bus_match_signal(bus_, &device_slot_, "org.bluez", device.c_str(),
                             "org.freedesktop.DBus.Properties", "PropertiesChanged",
                             onDeviceChanged, &disconnected_);
  if (rc < 0) {
    error = std::string("cannot watch its signals: ") + std::strerror(-rc);
    return false;
  }
  ErrorGuard e;
  rc = sd_bus_call_method(bus_, "org.bluez", characteristic.c_str(),
                          "org.bluez.GattCharacteristic1", "StartNotify", &e.error, nullptr, "");
  if (rc < 0) {
    error = "StartNotify on " + characteristic + ": " + busError(rc, e.error);
    return false;
  }
  subscribed_ = true;
  return true;
}

long BleGattTransport::read(uint8_t* buffer, std::size_t size, double timeout, std::string& error) {
  if (!subscribed_) return Transport::read(buffer, size, timeout, error);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::microseconds(static_cast<long>(std::max(0.0, timeout) * 1e6));
  while (true) {
    if (values_read_ < values_.size()) {
      const std::size_t n = std::min(size, values_.size() - values_read_);
      std::memcpy(buffer, values_.data() + values_read_, n);
      values_read_ += n;
      if (values_read_ == values_.size()) {
        values_.clear();
        values_read_ = 0;
      }
      return static_cast<long>(n);
    }
    if (disconnected_) {
      error = "ble " + address_ + ": the device disconnected";
      close();
      return -1;
    }
    const int rc = sd_bus_process(bus_, nullptr);
    if (rc < 0) {
      error = "ble " + address_ + ": D-Bus: " + std::strerror(-rc);
      close();
      return -1;
    }
    if (rc > 0) continue;  // a message was handled: there may be more
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return 0;
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - now);
    if (sd_bus_wait(bus_, static_cast<uint64_t>(left.count())) < 0) {
      error = "ble " + address_ + ": the system D-Bus closed";
      close();
      return -1;
    }
  }
}

bool BleGattTransport::open(std::string& error) {
  close();
  warnings_.clear();
  std::string device, characteristic;
  const bool ok = connectDevice(device, error) &&
                  findCharacteristic(device, characteristic, error) &&
                  startNotifications(characteristic, device, error);
  if (!ok) {
    error = "ble " + address_ + ": " + error;
    close();
  }
  return ok;
}

bool BleGattTransport::connectDevice(std::string& device, std::string& error) {
  int rc = sd_bus_open_system(&bus_);
  if (rc < 0) {
    error = std::string("cannot reach the system D-Bus: ") + std::strerror(-rc);
    bus_ = nullptr;
    return false;
  }
  sd_bus_set_method_call_timeout(bus_, static_cast<uint64_t>(connect_timeout_ * 1e6));
  ManagedObjects objects;
  if (!managedObjects(bus_, objects, error)) return false;
  std::vector<std::string> others;
  device = findDevice(objects, address_, adapter_, others);
  if (device.empty()) {
    std::string seen;
    for (const auto& o : others) seen += (seen.empty() ? "" : ", ") + o;
    error = "BlueZ knows no such device" + (adapter_.empty() ? std::string() : " on " + adapter_) +
            " (pair it or let `bluetoothctl scan le` see it; BlueZ knows " +
            (seen.empty() ? "none" : seen) + ")";
    return false;
  }
  bool connected = false;
  if (!deviceProperty(bus_, device, "Connected", connected, error)) return false;
  if (!connected) {
    ErrorGuard e;
    rc = sd_bus_call_method(bus_, "org.bluez", device.c_str(), "org.bluez.Device1", "Connect",
                            &e.error, nullptr, "");
    if (rc < 0) {
      error = "connect: " + busError(rc, e.error);
      return false;
    }
  }
  const bool resolved = waitUntil(
      connect_timeout_,
      [&](std::string& why) {
        bool r = false;
        return deviceProperty(bus_, device, "ServicesResolved", r, why) && r;
      },
      error);
  if (!resolved && error.empty()) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", connect_timeout_);
    error = std::string("services not resolved within ") + limit + " s";
  }
  return resolved;
}

bool BleGattTransport::findCharacteristic(const std::string& device, std::string& characteristic,
                                          std::string& error) {
  ManagedObjects objects;  // again: the services appear once resolved
  if (!managedObjects(bus_, objects, error)) return false;
  write_path_.clear();
  write_problem_.clear();
  std::vector<std::string> uuids;
  for (const auto& [path, interfaces] : objects) {
    if (path.compare(0, device.size() + 1, device + "/") != 0) continue;
    const auto c = interfaces.find("org.bluez.GattCharacteristic1");
    if (c == interfaces.end()) continue;
    const auto u = c->second.strings.find("UUID");
    const std::string uuid = u == c->second.strings.end() ? "" : lower(u->second);
    uuids.push_back(uuid);
    const auto f = c->second.lists.find("Flags");
    const std::vector<std::string> flags =
        f == c->second.lists.end() ? std::vector<std::string>() : f->second;
    if (uuid == write_uuid_) noteWriteCharacteristic(path, flags);
    if (uuid != notify_uuid_ || !characteristic.empty()) continue;
    const bool notifies = std::any_of(flags.begin(), flags.end(), [](const std::string& flag) {
      return flag == "notify" || flag == "indicate";
    });
    if (!notifies) {
      error = "characteristic " + notify_uuid_ + " (" + path + ") neither notifies nor indicates";
      return false;
    }
    characteristic = path;
  }
  std::string list;
  for (const auto& u : uuids) list += (list.empty() ? "" : ", ") + u;
  if (write_path_.empty() && write_problem_.empty())
    write_problem_ = "no characteristic " + write_uuid_ + " to write to (the device has " +
                     (list.empty() ? "none" : list) + "; choose one with ?write=UUID)";
  if (!characteristic.empty()) return true;
  error = "no characteristic " + notify_uuid_ + " (the device has " +
          (list.empty() ? "none" : list) + "; choose one with ?notify=UUID)";
  return false;
}

void BleGattTransport::noteWriteCharacteristic(const std::string& path,
                                               const std::vector<std::string>& flags) {
  const auto has = [&](const char* flag) {
    return std::find(flags.begin(), flags.end(), flag) != flags.end();
  };
  if (has("write") || has("write-without-response")) {
    write_path_ = path;
    write_type_ = has("write") ? "request" : "command";
    write_problem_.clear();
    return;
  }
  std::string list;
  for (const auto& flag : flags) list += (list.empty() ? "" : ",") + flag;
  write_problem_ = "characteristic " + write_uuid_ + " (" + path +
                   ") is not writable (flags: " + (list.empty() ? "none" : list) + ")";
}

bool BleGattTransport::write(const uint8_t* data, std::size_t size, std::string& error) {
  if (!isOpen() || bus_ == nullptr) {
    error = "ble " + address_ + ": not open";
    return false;
  }
  if (write_path_.empty()) {
    error = "ble " + address_ + ": " + write_problem_;
    return false;
  }
  MessageGuard call, reply;
  ErrorGuard e;
  int rc = sd_bus_message_new_method_call(bus_, &call.m, "org.bluez", write_path_.c_str(),
                                          "org.bluez.GattCharacteristic1", "WriteValue");
  if (rc >= 0) rc = sd_bus_message_append_array(call.m, 'y', data, size);
  if (rc >= 0) rc = sd_bus_message_append(call.m, "a{sv}", 1, "type", "s", write_type_.c_str());
  if (rc >= 0) rc = sd_bus_call(bus_, call.m, 0, &e.error, &reply.m);
  if (rc < 0) {
    error = "ble " + address_ + ": WriteValue on " + write_uuid_ + " (" + write_path_ +
            "): " + busError(rc, e.error);
    return false;
  }
  return true;
}

bool BleGattTransport::startNotifications(const std::string& characteristic,
                                          const std::string& device, std::string& error) {
  ErrorGuard e;
  MessageGuard reply;
  int rc =
      sd_bus_call_method(bus_, "org.bluez", characteristic.c_str(), "org.bluez.GattCharacteristic1",
                         "AcquireNotify", &e.error, &reply.m, "a{sv}", 0);
  int fd = -1;
  uint16_t mtu = 0;
  if (rc >= 0) rc = sd_bus_message_read(reply.m, "hq", &fd, &mtu);
  if (rc < 0) {
    // BlueZ acquires only plain notifications that nobody else holds: subscribe instead.
    const std::string refused = busError(rc, e.error);
    if (!subscribe(characteristic, device, error)) {
      error = "AcquireNotify on " + characteristic + ": " + refused + "; " + error;
      return false;
    }
    warnings_.push_back("ble " + address_ + ": AcquireNotify refused (" + refused +
                        "): reading the characteristic's values from D-Bus signals instead");
    return true;
  }
  // The descriptor belongs to the reply: keep a copy of our own.
  fd_ = ::fcntl(fd, F_DUPFD_CLOEXEC, 3);
  if (fd_ < 0) {
    error = std::string("notify socket: ") + std::strerror(errno);
    return false;
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  if (mtu < 23)
    warnings_.push_back("ble " + address_ + ": BlueZ gave an MTU of " + std::to_string(mtu));
  return true;
}

}  // namespace pdr_driver
