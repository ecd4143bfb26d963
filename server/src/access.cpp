#include "sph/server/access.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace sph::server {
namespace {

// Compares every byte whatever the first difference, so the time taken says nothing of a token.
bool constant_time_equal(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace

AccessTable AccessTable::parse(const std::string& text, const std::string& file) {
  AccessTable t;
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> numbers;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.empty()) continue;
    rows.push_back(w);
    numbers.push_back(n);
  }
  if (rows.empty()) throw std::runtime_error(file + ": holds no token");
  if (rows.size() == 1 && rows[0].size() == 1) return single(rows[0][0]);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& w = rows[r];
    const std::string where = file + ":" + std::to_string(numbers[r]);
    if (w.size() < 2 || w.size() > 3) throw std::runtime_error(where + ": expected 'TOKEN USER [ROLE]'");
    if (w[0].size() < 16) throw std::runtime_error(where + ": a token must be at least 16 characters");
    Caller c{w[1], false};
    if (w.size() == 3) {
      if (w[2] == "admin") c.admin = true;
      else if (w[2] != "user") throw std::runtime_error(where + ": role '" + w[2] + "' is not user or admin");
    }
    if (t.by_token_.count(w[0])) throw std::runtime_error(where + ": this token is given twice");
    t.by_token_[w[0]] = c;
  }
  return t;
}

AccessTable AccessTable::single(const std::string& token) {
  AccessTable t;
  t.by_token_[token] = Caller{"admin", true};
  return t;
}

std::optional<Caller> AccessTable::authenticate(const std::string& authorization) const {
  if (open()) return Caller{"", true};
  const std::string prefix = "Bearer ";
  if (authorization.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string token = authorization.substr(prefix.size());
  std::optional<Caller> found;
  for (const auto& [t, c] : by_token_)
    if (constant_time_equal(t, token)) found = c;
  return found;
}

}  // namespace sph::server
