#include "core/parameter_table.hpp"

namespace runbot::core {

namespace {
bool same_name(const char* a, const char* b) {
  for (; *a != '\0' && *a == *b; ++a, ++b) {
  }
  return *a == *b;
}
}  // namespace

const ParamInfo* find_param(const char* name) {
  if (name == nullptr) return nullptr;
  for (const ParamInfo& p : kParamTable) {
    if (same_name(p.name, name)) return &p;
  }
  return nullptr;
}

}  // namespace runbot::core
