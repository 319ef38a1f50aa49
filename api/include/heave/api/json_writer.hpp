#pragma once
// A small streaming JSON writer for responses. Doubles are written in the shortest form that reads
// back exactly (fmt's Dragonbox; whole numbers through the integer path), several times faster than
// building a nlohmann::json tree for the long numeric columns of trajectories; commas are placed by
// the writer, so callers cannot produce invalid JSON.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace heave::api {

// Appends v to out as a JSON string (quoted, escaped); bytes that are not valid UTF-8 become U+FFFD,
// so the result is valid JSON whatever v holds.
void append_json_string(std::string& out, std::string_view v);

class JsonWriter {
 public:
  JsonWriter() { out_.reserve(4096); }

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);

  JsonWriter& value(double v);  // a non-finite value is written as null (the core never returns one)
  JsonWriter& value(long long v);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(unsigned long long v);  // written exactly, every digit (seeds are below 2^53)
  JsonWriter& value(unsigned long v) { return value(static_cast<unsigned long long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& null();
  JsonWriter& numbers(std::span<const double> values);

  // key + value in one call
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }

  const std::string& str() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  void separate();
  void number(double v);

  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace heave::api
