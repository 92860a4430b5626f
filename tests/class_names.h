// The names of a cell's classes: the slow, obviously correct view of a cell that the
// class copy and class edit tests compare against, whatever bits the names sit on.
#pragma once

#include <set>
#include <string>

#include "ctab/class_set.h"

namespace ctab::test {

inline std::set<std::string> classNamesOf(ClassBits bits, const ClassSet& set) {
  std::set<std::string> out;
  for (int i = 0; i < set.size(); ++i)
    if (bits & (1u << i)) out.insert(set.at(i).name);
  return out;
}

}  // namespace ctab::test
