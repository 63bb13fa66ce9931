// A strict little JSON reader for the tests (standard library only): enough to check that
// `runbot sim --json` prints ONE valid object and to read its values.
#pragma once

#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace runbot::testing {

struct JsonValue {
  enum Kind { null, boolean, number, string, array, object } kind = null;
  bool b = false;
  double n = 0.0;
  std::string s;
  std::vector<JsonValue> items;
  std::map<std::string, JsonValue> members;
};

class JsonReader {
 public:
  explicit JsonReader(const std::string& text) : t_(text) {}
  // Parses one value that must fill the whole text (whitespace aside).
  bool parse(JsonValue& out) {
    if (!value(out)) return false;
    ws();
    return p_ == t_.size();
  }

 private:
  void ws() {
    while (p_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[p_]))) ++p_;
  }
  bool lit(const char* w) {
    const std::string s(w);
    if (t_.compare(p_, s.size(), s) != 0) return false;
    p_ += s.size();
    return true;
  }
  bool str(std::string& out) {
    if (p_ >= t_.size() || t_[p_] != '"') return false;
    ++p_;
    while (p_ < t_.size() && t_[p_] != '"') {
      char c = t_[p_++];
      if (static_cast<unsigned char>(c) < 0x20) return false;
      if (c == '\\') {
        if (p_ >= t_.size()) return false;
        const char e = t_[p_++];
        if (e == 'u') {
          if (p_ + 4 > t_.size()) return false;
          c = static_cast<char>(std::strtol(t_.substr(p_, 4).c_str(), nullptr, 16));
          p_ += 4;
        } else if (e == 'n') {
          c = '\n';
        } else if (e == 't') {
          c = '\t';
        } else if (e == '"' || e == '\\' || e == '/') {
          c = e;
        } else {
          return false;
        }
      }
      out += c;
    }
    if (p_ >= t_.size()) return false;
    ++p_;
    return true;
  }
  bool value(JsonValue& v) {
    ws();
    if (p_ >= t_.size()) return false;
    const char c = t_[p_];
    if (c == '{') {
      v.kind = JsonValue::object;
      ++p_;
      ws();
      if (p_ < t_.size() && t_[p_] == '}') return ++p_, true;
      for (;;) {
        ws();
        std::string key;
        if (!str(key)) return false;
        ws();
        if (p_ >= t_.size() || t_[p_++] != ':') return false;
        JsonValue m;
        if (!value(m)) return false;
        if (v.members.count(key)) return false;  // duplicate keys are a bug
        v.members[key] = m;
        ws();
        if (p_ < t_.size() && t_[p_] == ',') { ++p_; continue; }
        if (p_ < t_.size() && t_[p_] == '}') return ++p_, true;
        return false;
      }
    }
    if (c == '[') {
      v.kind = JsonValue::array;
      ++p_;
      ws();
      if (p_ < t_.size() && t_[p_] == ']') return ++p_, true;
      for (;;) {
        JsonValue m;
        if (!value(m)) return false;
        v.items.push_back(m);
        ws();
        if (p_ < t_.size() && t_[p_] == ',') { ++p_; continue; }
        if (p_ < t_.size() && t_[p_] == ']') return ++p_, true;
        return false;
      }
    }
    if (c == '"') {
      v.kind = JsonValue::string;
      return str(v.s);
    }
    if (lit("true")) { v.kind = JsonValue::boolean; v.b = true; return true; }
    if (lit("false")) { v.kind = JsonValue::boolean; v.b = false; return true; }
    if (lit("null")) { v.kind = JsonValue::null; return true; }
    const char* begin = t_.c_str() + p_;
    char* end = nullptr;
    v.n = std::strtod(begin, &end);
    if (end == begin) return false;
    v.kind = JsonValue::number;
    p_ += static_cast<std::size_t>(end - begin);
    return true;
  }
  const std::string& t_;
  std::size_t p_ = 0;
};

}  // namespace runbot::testing
