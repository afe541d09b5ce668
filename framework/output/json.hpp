#pragma once
// A small JSON value of our own for run summaries (summary.json) and other
// machine-readable results: null, bool, number, string, array, and object with keys kept
// in insertion order (so a summary reads in the order it was built). The writer always
// produces valid JSON -- strings are escaped and non-finite numbers, which JSON cannot
// express, are written as null. The parser accepts standard JSON (RFC 8259), enough to read
// our own files back in tests and tools.
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ispg {

class JsonValue {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };
  using Array = std::vector<JsonValue>;
  using Member = std::pair<std::string, JsonValue>;
  using Object = std::vector<Member>;

  JsonValue() = default;  ///< null
  JsonValue(std::nullptr_t) {}
  JsonValue(bool value) : kind_(Kind::Bool), bool_(value) {}
  /// Any arithmetic type but bool becomes a number (stored as a double).
  template <class T, std::enable_if_t<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, int> = 0>
  JsonValue(T value) : kind_(Kind::Number), number_(static_cast<double>(value)) {}
  JsonValue(const char* value) : kind_(Kind::String), string_(value) {}
  JsonValue(std::string value) : kind_(Kind::String), string_(std::move(value)) {}

  static JsonValue array() { return JsonValue(Kind::Array); }
  static JsonValue object() { return JsonValue(Kind::Object); }

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_bool() const { return kind_ == Kind::Bool; }
  bool is_number() const { return kind_ == Kind::Number; }
  bool is_string() const { return kind_ == Kind::String; }
  bool is_array() const { return kind_ == Kind::Array; }
  bool is_object() const { return kind_ == Kind::Object; }

  /// The value as the given kind; throws ispg::Error naming the actual kind otherwise.
  bool as_bool() const;
  double as_number() const;
  const std::string& as_string() const;

  // --- arrays -------------------------------------------------------------------------
  /// Appends to an array (a null value becomes an empty array first).
  void push_back(JsonValue value);
  const Array& elements() const;
  /// Element `index` of an array; throws if out of range.
  const JsonValue& operator[](std::size_t index) const;
  JsonValue& operator[](std::size_t index);
  /// Number of elements of an array or members of an object.
  std::size_t size() const;

  // --- objects ------------------------------------------------------------------------
  /// The member `key`, inserted as null at the end if absent (a null value becomes an
  /// empty object first). Assigning to an existing key keeps its position.
  JsonValue& operator[](const std::string& key);
  JsonValue& operator[](const char* key) { return (*this)[std::string(key)]; }
  /// The member `key`; throws ispg::Error listing the keys present if absent.
  const JsonValue& at(const std::string& key) const;
  bool contains(const std::string& key) const;
  const Object& members() const;

  /// Deep equality; numbers compare with ==, so NaN != NaN.
  friend bool operator==(const JsonValue& a, const JsonValue& b);
  friend bool operator!=(const JsonValue& a, const JsonValue& b) { return !(a == b); }

 private:
  explicit JsonValue(Kind kind) : kind_(kind) {}
  void require(Kind kind, const char* operation) const;

  Kind kind_ = Kind::Null;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  Array array_;
  Object object_;
};

const char* to_string(JsonValue::Kind kind);

/// JSON text of `value`. indent > 0 pretty-prints with that many spaces per level; 0 gives
/// one line. Numbers are written in the shortest form that reads back to the same double.
std::string to_json(const JsonValue& value, int indent = 2);

/// Parses JSON text; throws ispg::Error with line and column on malformed input.
JsonValue parse_json(const std::string& text);

/// Writes `value` (pretty, with a final newline) to `path` atomically: to a temporary
/// file beside it, then renamed over `path`, so readers never see a half-written file.
void write_json_file(const std::string& path, const JsonValue& value);
/// Reads and parses a JSON file; errors name the file.
JsonValue read_json_file(const std::string& path);

}  // namespace ispg
