#include "framework/output/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/output/atomic_file.hpp"

namespace ispg {

// --- JsonValue ----------------------------------------------------------------------------

const char* to_string(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::Null: return "null";
    case JsonValue::Kind::Bool: return "bool";
    case JsonValue::Kind::Number: return "number";
    case JsonValue::Kind::String: return "string";
    case JsonValue::Kind::Array: return "array";
    case JsonValue::Kind::Object: return "object";
  }
  return "?";
}

void JsonValue::require(Kind kind, const char* operation) const {
  if (kind_ != kind)
    throw Error(std::string("JSON: ") + operation + " needs a " + to_string(kind) + " value, but this value is a " +
                to_string(kind_));
}

bool JsonValue::as_bool() const {
  require(Kind::Bool, "as_bool()");
  return bool_;
}

double JsonValue::as_number() const {
  require(Kind::Number, "as_number()");
  return number_;
}

const std::string& JsonValue::as_string() const {
  require(Kind::String, "as_string()");
  return string_;
}

void JsonValue::push_back(JsonValue value) {
  if (kind_ == Kind::Null) kind_ = Kind::Array;
  require(Kind::Array, "push_back()");
  array_.push_back(std::move(value));
}

const JsonValue::Array& JsonValue::elements() const {
  require(Kind::Array, "elements()");
  return array_;
}

const JsonValue& JsonValue::operator[](std::size_t index) const {
  require(Kind::Array, "operator[](index)");
  if (index >= array_.size())
    throw Error("JSON: index " + std::to_string(index) + " is out of range for an array of " +
                std::to_string(array_.size()) + " elements");
  return array_[index];
}

JsonValue& JsonValue::operator[](std::size_t index) {
  return const_cast<JsonValue&>(static_cast<const JsonValue&>(*this)[index]);
}

std::size_t JsonValue::size() const {
  if (kind_ == Kind::Array) return array_.size();
  if (kind_ == Kind::Object) return object_.size();
  throw Error(std::string("JSON: size() needs an array or object, but this value is a ") + to_string(kind_));
}

JsonValue& JsonValue::operator[](const std::string& key) {
  if (kind_ == Kind::Null) kind_ = Kind::Object;
  require(Kind::Object, "operator[](key)");
  for (auto& member : object_)
    if (member.first == key) return member.second;
  object_.emplace_back(key, JsonValue());
  return object_.back().second;
}

const JsonValue& JsonValue::at(const std::string& key) const {
  require(Kind::Object, "at(key)");
  for (const auto& member : object_)
    if (member.first == key) return member.second;
  std::string keys;
  for (const auto& member : object_) keys += (keys.empty() ? "" : ", ") + ("\"" + member.first + "\"");
  throw Error("JSON: object has no key \"" + key + "\"; its keys are: " + (keys.empty() ? "(none)" : keys));
}

bool JsonValue::contains(const std::string& key) const {
  if (kind_ != Kind::Object) return false;
  for (const auto& member : object_)
    if (member.first == key) return true;
  return false;
}

const JsonValue::Object& JsonValue::members() const {
  require(Kind::Object, "members()");
  return object_;
}

bool operator==(const JsonValue& a, const JsonValue& b) {
  if (a.kind_ != b.kind_) return false;
  switch (a.kind_) {
    case JsonValue::Kind::Null: return true;
    case JsonValue::Kind::Bool: return a.bool_ == b.bool_;
    case JsonValue::Kind::Number: return a.number_ == b.number_;
    case JsonValue::Kind::String: return a.string_ == b.string_;
    case JsonValue::Kind::Array: return a.array_ == b.array_;
    case JsonValue::Kind::Object: return a.object_ == b.object_;
  }
  return false;
}

// --- writer ------------------------------------------------------------------------------

namespace {

void write_string(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (byte < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(byte));
          out += escaped;
        } else {
          out += c;  // UTF-8 passes through unchanged
        }
    }
  }
  out += '"';
}

/// The shortest of %.15g, %.16g, %.17g that reads back to exactly `v` (17 always does).
void write_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";  // JSON has no NaN or infinity
    return;
  }
  char buffer[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  out += buffer;
}

void write_value(std::string& out, const JsonValue& v, int indent, int depth) {
  const auto newline = [&](int level) {
    if (indent <= 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent * level), ' ');
  };
  switch (v.kind()) {
    case JsonValue::Kind::Null: out += "null"; break;
    case JsonValue::Kind::Bool: out += v.as_bool() ? "true" : "false"; break;
    case JsonValue::Kind::Number: write_number(out, v.as_number()); break;
    case JsonValue::Kind::String: write_string(out, v.as_string()); break;
    case JsonValue::Kind::Array: {
      const auto& elements = v.elements();
      out += '[';
      for (std::size_t i = 0; i < elements.size(); ++i) {
        if (i > 0) out += ',';
        newline(depth + 1);
        write_value(out, elements[i], indent, depth + 1);
      }
      if (!elements.empty()) newline(depth);
      out += ']';
      break;
    }
    case JsonValue::Kind::Object: {
      const auto& members = v.members();
      out += '{';
      for (std::size_t i = 0; i < members.size(); ++i) {
        if (i > 0) out += ',';
        newline(depth + 1);
        write_string(out, members[i].first);
        out += indent > 0 ? ": " : ":";
        write_value(out, members[i].second, indent, depth + 1);
      }
      if (!members.empty()) newline(depth);
      out += '}';
      break;
    }
  }
}

// --- parser ------------------------------------------------------------------------------

class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  JsonValue parse_document() {
    skip_whitespace();
    JsonValue value = parse_value(0);
    skip_whitespace();
    if (pos_ != text_.size()) fail("unexpected text after the JSON value");
    return value;
  }

 private:
  // Nesting deeper than this is refused rather than risking the stack.
  static constexpr int kMaxDepth = 512;

  [[noreturn]] void fail(const std::string& what) const {
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw Error("JSON parse error at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
                what);
  }

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }

  void skip_whitespace() {
    while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) ++pos_;
  }

  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }

  void expect_word(const char* word) {
    for (const char* w = word; *w != '\0'; ++w) {
      if (peek() != *w) fail(std::string("expected '") + word + "'");
      ++pos_;
    }
  }

  JsonValue parse_value(int depth) {
    if (depth > kMaxDepth) fail("nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    switch (peek()) {
      case '{': return parse_object(depth);
      case '[': return parse_array(depth);
      case '"': return JsonValue(parse_string());
      case 't': expect_word("true"); return JsonValue(true);
      case 'f': expect_word("false"); return JsonValue(false);
      case 'n': expect_word("null"); return JsonValue();
      default:
        if (peek() == '-' || (peek() >= '0' && peek() <= '9')) return JsonValue(parse_number());
        fail(at_end() ? "unexpected end of input; expected a value" : "expected a value");
    }
  }

  JsonValue parse_object(int depth) {
    expect('{');
    JsonValue object = JsonValue::object();
    skip_whitespace();
    if (peek() == '}') {
      ++pos_;
      return object;
    }
    while (true) {
      skip_whitespace();
      if (peek() != '"') fail("expected a string key");
      std::string key = parse_string();
      skip_whitespace();
      expect(':');
      skip_whitespace();
      object[key] = parse_value(depth + 1);
      skip_whitespace();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      expect('}');
      return object;
    }
  }

  JsonValue parse_array(int depth) {
    expect('[');
    JsonValue array = JsonValue::array();
    skip_whitespace();
    if (peek() == ']') {
      ++pos_;
      return array;
    }
    while (true) {
      skip_whitespace();
      array.push_back(parse_value(depth + 1));
      skip_whitespace();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      expect(']');
      return array;
    }
  }

  double parse_number() {
    // Check the JSON grammar first: strtod alone would also accept "0x1p3", "inf", "1.".
    const std::size_t start = pos_;
    const auto digits = [&] {
      const std::size_t first = pos_;
      while (peek() >= '0' && peek() <= '9') ++pos_;
      return pos_ > first;
    };
    if (peek() == '-') ++pos_;
    if (peek() == '0') {
      ++pos_;
    } else if (!digits()) {
      fail("expected digits in a number");
    }
    if (peek() == '.') {
      ++pos_;
      if (!digits()) fail("expected digits after the decimal point");
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (!digits()) fail("expected digits in the exponent");
    }
    return std::strtod(text_.substr(start, pos_ - start).c_str(), nullptr);
  }

  unsigned parse_hex4() {
    unsigned code = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = peek();
      code <<= 4;
      if (c >= '0' && c <= '9') code |= static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f') code |= static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') code |= static_cast<unsigned>(c - 'A' + 10);
      else fail("expected four hexadecimal digits after \\u");
      ++pos_;
    }
    return code;
  }

  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::string parse_string() {
    expect('"');
    std::string out;
    while (true) {
      if (at_end()) fail("unterminated string");
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) {
        --pos_;
        fail("control character in a string (it must be escaped)");
      }
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = peek();
      ++pos_;
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned code = parse_hex4();
          if (code >= 0xD800 && code <= 0xDBFF) {  // high surrogate: a low one must follow
            if (peek() != '\\') fail("unpaired UTF-16 surrogate in \\u escape");
            ++pos_;
            expect('u');
            const unsigned low = parse_hex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("invalid low UTF-16 surrogate in \\u escape");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code <= 0xDFFF) {
            fail("unpaired UTF-16 surrogate in \\u escape");
          }
          append_utf8(out, code);
          break;
        }
        default:
          --pos_;
          fail("invalid escape sequence in a string");
      }
    }
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string to_json(const JsonValue& value, int indent) {
  std::string out;
  write_value(out, value, indent, 0);
  return out;
}

JsonValue parse_json(const std::string& text) { return Parser(text).parse_document(); }

void write_json_file(const std::string& path, const JsonValue& value) {
  write_file_atomically(path, to_json(value, 2) + "\n");
}

JsonValue read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("could not open JSON file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return parse_json(text.str());
  } catch (const Error& e) {
    throw Error("in '" + path + "': " + e.what());
  }
}

}  // namespace ispg
