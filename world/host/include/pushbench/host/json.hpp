// A minimal JSON writer for summary.json: objects, arrays, strings, numbers.
// Non-finite numbers are written as null, so the output is always valid JSON.
#pragma once

#include <string>
#include <vector>

namespace pb::host {

class JsonWriter {
 public:
  JsonWriter& beginObject(const char* key = nullptr);
  JsonWriter& endObject();
  JsonWriter& beginArray(const char* key = nullptr);
  JsonWriter& endArray();
  JsonWriter& value(const char* key, double v);
  JsonWriter& value(const char* key, long v);
  JsonWriter& value(const char* key, bool v);
  JsonWriter& value(const char* key, const std::string& v);
  JsonWriter& value(const char* key, const char* v) { return value(key, std::string(v)); }
  JsonWriter& null(const char* key);
  const std::string& str() const { return out_; }

  static std::string quote(const std::string& s);
  static std::string number(double v);  // %.17g, or null if not finite

 private:
  void key(const char* k);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
};

}  // namespace pb::host
