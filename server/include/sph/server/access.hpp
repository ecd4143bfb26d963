#pragma once
// Who may call: named clients, each by a bearer token. A token file has one client a line,
//   TOKEN USER [ROLE]      ROLE: user (the default) or admin
// with blank lines and '#' comments ignored; a file of one bare token (the older form) is one
// admin called "admin". A user sees, watches, fetches and cancels their own jobs; an admin all.
// With no tokens configured every caller is an anonymous admin (loopback use).
#include <map>
#include <optional>
#include <string>

namespace sph::server {

struct Caller {
  std::string user;  // "" for the anonymous caller of a daemon without tokens
  bool admin = false;
  // May this caller see a job of `owner`?
  bool may_see(const std::string& owner) const { return admin || owner == user; }
};

class AccessTable {
 public:
  AccessTable() = default;  // no tokens: everyone is an anonymous admin
  // Parses a token file's text. Throws std::runtime_error naming the line and why.
  static AccessTable parse(const std::string& text, const std::string& file_for_errors);
  // One shared token (SPHD_TOKEN): one admin.
  static AccessTable single(const std::string& token);

  bool open() const { return by_token_.empty(); }
  std::size_t clients() const { return by_token_.size(); }
  // The caller an `authorization` header value names ("Bearer TOKEN"); nullopt: refused.
  std::optional<Caller> authenticate(const std::string& authorization) const;

 private:
  std::map<std::string, Caller> by_token_;
};

}  // namespace sph::server
