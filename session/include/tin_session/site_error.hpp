// The one exception of tin_session: a site file that cannot be opened, read
// or changed, or an edit that cannot be applied. what() names the site file
// first ("PATH: REASON"); the reasons are listed where they are thrown
// (site.hpp, session.hpp).
#pragma once

#include <stdexcept>
#include <string>

namespace tin::session {

struct SiteError : std::runtime_error {
  enum class Kind {
    bad_file,  // Missing, foreign, corrupt, truncated, or of another layout version.
    locked,    // Another process holds the site's write lock.
    bad_edit,  // The edit does not apply (unknown id, duplicate point, ...): nothing changed.
  };
  Kind kind;
  SiteError(Kind why, const std::string& message) : std::runtime_error(message), kind(why) {}
};

}  // namespace tin::session
