#include "xsens_reader.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pdr_fusion {
namespace test {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

XsensRecording readXsensText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  XsensRecording rec;
  std::string line;
  if (!std::getline(in, line) ||
      std::sscanf(line.c_str(), "Acquisition frequency: %lf Hz", &rec.rate_hz) != 1 ||
      !(rec.rate_hz > 0.0)) {
    throw std::runtime_error(path + ":1: expected 'Acquisition frequency: N Hz'");
  }
  if (!std::getline(in, line)) throw std::runtime_error(path + ":2: missing header");
  std::map<std::string, int> col;
  {
    std::stringstream ss(line);
    std::string name;
    int i = 0;
    while (std::getline(ss, name, '\t')) {
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      col[name] = i++;
    }
  }
  const char* required[] = {"PacketCounter", "Acc_X", "Acc_Y", "Acc_Z", "Gyr_X", "Gyr_Y", "Gyr_Z"};
  for (const char* r : required) {
    if (!col.count(r)) throw std::runtime_error(path + ":2: header has no column " + r);
  }
  rec.has_mag = col.count("Mag_X") && col.count("Mag_Y") && col.count("Mag_Z");
  long line_no = 2;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, '\t')) {
      char* end = nullptr;
      const double x = std::strtod(field.c_str(), &end);
      if (end == field.c_str()) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": field " +
                                 std::to_string(v.size() + 1) + " '" + field + "' is not a number");
      }
      v.push_back(x);
    }
    auto get = [&](const char* name) {
      const int c = col.at(name);
      if (c >= static_cast<int>(v.size())) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": missing field " + name);
      }
      return v[c];
    };
    XsensRecording::Row r;
    r.counter = static_cast<long>(get("PacketCounter"));
    r.t = r.counter / rec.rate_hz;
    r.acc = {get("Acc_X"), get("Acc_Y"), get("Acc_Z")};
    r.gyr = {get("Gyr_X"), get("Gyr_Y"), get("Gyr_Z")};
    if (rec.has_mag) r.mag = {get("Mag_X"), get("Mag_Y"), get("Mag_Z")};
    rec.rows.push_back(r);
  }
  return rec;
}

namespace {
std::size_t valueStart(const std::string& text, const std::string& key, const std::string& file) {
  const std::string quoted = "\"" + key + "\"";
  const std::size_t k = text.find(quoted);
  if (k == std::string::npos) throw std::runtime_error(file + ": no key '" + key + "'");
  const std::size_t colon = text.find(':', k + quoted.size());
  if (colon == std::string::npos) throw std::runtime_error(file + ": key '" + key + "' no value");
  return colon + 1;
}
}  // namespace

double jsonNumber(const std::string& text, const std::string& key, const std::string& file) {
  const std::size_t p = valueStart(text, key, file);
  char* end = nullptr;
  const double v = std::strtod(text.c_str() + p, &end);
  if (end == text.c_str() + p) {
    throw std::runtime_error(file + ": value of '" + key + "' is not a number");
  }
  return v;
}

std::vector<double> jsonNumberList(const std::string& text, const std::string& key,
                                   const std::string& file) {
  std::size_t p = valueStart(text, key, file);
  while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
  if (p >= text.size() || text[p] != '[') {
    throw std::runtime_error(file + ": value of '" + key + "' is not a list");
  }
  std::vector<double> out;
  int depth = 0;
  for (; p < text.size(); ++p) {
    const char c = text[p];
    if (c == '[') {
      ++depth;
    } else if (c == ']') {
      if (--depth == 0) return out;
    } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      char* end = nullptr;
      out.push_back(std::strtod(text.c_str() + p, &end));
      p = static_cast<std::size_t>(end - text.c_str()) - 1;
    } else if (c != ',' && !std::isspace(static_cast<unsigned char>(c))) {
      throw std::runtime_error(file + ": unexpected '" + std::string(1, c) + "' in '" + key + "'");
    }
  }
  throw std::runtime_error(file + ": list '" + key + "' is not closed");
}

std::size_t jsonPairCount(const std::string& text, const std::string& key,
                          const std::string& file) {
  const std::vector<double> v = jsonNumberList(text, key, file);
  if (v.size() % 2 != 0) {
    throw std::runtime_error(file + ": '" + key + "' does not hold pairs");
  }
  return v.size() / 2;
}

}  // namespace test
}  // namespace pdr_fusion
