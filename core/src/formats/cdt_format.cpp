#include "ctab/formats/cdt_format.h"

#include <charconv>
#include <sstream>

namespace ctab {
namespace {

constexpr int kCdtVersion = 1;

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;)
    words.push_back(w);
  return words;
}

std::optional<int> parseInt(const std::string& s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// "7" or "4-9" -> [first, last].
bool parseLevels(const std::string& s, int& first, int& last) {
  const auto dash = s.find('-');
  const auto a = parseInt(s.substr(0, dash));
  const auto b = dash == std::string::npos ? a : parseInt(s.substr(dash + 1));
  if (!a || !b) return false;
  first = *a;
  last = *b;
  return true;
}

}  // namespace

std::string formatCdt(const CdtDocument& doc) {
  std::ostringstream out;
  out << "# Colour detection table (BabyTigers-98): per class and Y level (Y >> 3, 0..31)\n"
         "# one rectangle in the (Cb, Cr) plane, 8-bit inclusive bounds.\n"
      << "cdt " << kCdtVersion << "\n";
  for (const auto& [key, value] : doc.metadata) {
    std::string flat = value;
    for (char& c : flat)
      if (c == '\n' || c == '\r') c = ' ';
    std::string word = key.empty() ? "_" : key;  // a key is one word in this format
    for (char& c : word)
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
    out << "meta " << word << " " << flat << "\n";
  }
  const ClassSet& classes = doc.cdt.classes();
  for (const BaseClass& c : classes.all())
    out << "class " << c.name << " " << toHex(c.color) << "\n";
  out << "# rect CLASS LEVEL[-LEVEL] CB_MIN CB_MAX CR_MIN CR_MAX\n";
  for (int c = 0; c < classes.size(); ++c) {
    for (int level = 0; level < kCdtLevels;) {
      const auto& r = doc.cdt.rect(c, level);
      int last = level;
      while (last + 1 < kCdtLevels && doc.cdt.rect(c, last + 1) == r)
        ++last;
      if (r) {
        out << "rect " << classes.at(c).name << " " << level;
        if (last > level) out << "-" << last;
        out << " " << int(r->cbMin) << " " << int(r->cbMax) << " " << int(r->crMin) << " "
            << int(r->crMax) << "\n";
      }
      level = last + 1;
    }
  }
  return out.str();
}

Result<CdtDocument> parseCdt(const std::string& text, const std::string& path) {
  if (text.empty()) return fileError(path, "file is empty");
  std::istringstream in(text);
  ClassSet classes;
  Metadata metadata;
  struct PendingRect {
    int line, classIndex, first, last;
    CdtRect rect;
  };
  std::vector<PendingRect> rects;
  bool sawHeader = false;
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto at = [&](const std::string& what) {
      return fileError(path + ":" + std::to_string(lineNumber), what);
    };
    const auto words = splitWords(line);
    if (words.empty() || words[0][0] == '#') continue;
    if (!sawHeader) {
      if (words[0] != "cdt" || words.size() != 2 || !parseInt(words[1]))
        return at("not a colour detection table (the first line must be 'cdt 1')");
      const int version = *parseInt(words[1]);
      if (version > kCdtVersion)
        return at("format version " + words[1] + " is newer than this program reads (" +
                  std::to_string(kCdtVersion) + "); update Colortable Studio");
      if (version < 1) return at("unknown format version " + words[1]);
      sawHeader = true;
    } else if (words[0] == "meta") {
      if (words.size() < 2) return at("'meta' needs a key");
      // The key is the second word: look for it after the first ("meta" contains "eta").
      const auto keyEnd =
          line.find(words[1], line.find(words[0]) + words[0].size()) + words[1].size();
      const auto valueStart = line.find_first_not_of(" \t", keyEnd);
      metadata[words[1]] = valueStart == std::string::npos ? "" : line.substr(valueStart);
    } else if (words[0] == "class") {
      if (words.size() != 3) return at("expected 'class NAME #rrggbb'");
      const auto color = parseHexColor(words[2]);
      if (!color) return at("'" + words[2] + "' is not a colour of the form #rrggbb");
      if (classes.size() == kMaxClasses)
        return at("more than " + std::to_string(kMaxClasses) + " classes");
      Status added = classes.add({words[1], *color});
      if (!added) return at(added.error().message);
    } else if (words[0] == "rect") {
      if (words.size() != 7)
        return at("expected 'rect CLASS LEVEL[-LEVEL] CBMIN CBMAX CRMIN CRMAX'");
      const auto classIndex = classes.indexOf(words[1]);
      if (!classIndex)
        return at("unknown class '" + words[1] + "' (declare it with 'class' first)");
      int first, last;
      if (!parseLevels(words[2], first, last) || first < 0 || last >= kCdtLevels || first > last)
        return at("level '" + words[2] + "' is not a level or range within 0..31");
      int v[4];
      for (int i = 0; i < 4; ++i) {
        const auto n = parseInt(words[static_cast<std::size_t>(3 + i)]);
        if (!n || *n < 0 || *n > 255)
          return at("bound '" + words[static_cast<std::size_t>(3 + i)] + "' is not within 0..255");
        v[i] = *n;
      }
      if (v[0] > v[1] || v[2] > v[3]) return at("rectangle has a minimum above its maximum");
      rects.push_back({lineNumber, *classIndex, first, last,
                       CdtRect{static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]),
                               static_cast<std::uint8_t>(v[2]), static_cast<std::uint8_t>(v[3])}});
    } else {
      return at("unknown keyword '" + words[0] + "'");
    }
  }
  if (!sawHeader) return fileError(path, "not a colour detection table (no 'cdt 1' line)");
  CdtDocument doc{ColorDetectionTable(classes), std::move(metadata)};
  for (const PendingRect& p : rects) {
    for (int level = p.first; level <= p.last; ++level) {
      if (doc.cdt.rect(p.classIndex, level))
        return fileError(path + ":" + std::to_string(p.line),
                         "class '" + classes.at(p.classIndex).name +
                             "' has a second rectangle at level " + std::to_string(level));
      doc.cdt.setRect(p.classIndex, level, p.rect);
    }
  }
  return doc;
}

}  // namespace ctab
