// The method registry: every generalisation method furrow knows, one line each. A new method is
// a file in this folder defining `std::unique_ptr<Method> <name>()`, plus its line below.
#include <map>
#include <mutex>

#include "furrow/planner/error.h"
#include "furrow/planner/generalize.h"

#define FURROW_METHODS(M) \
  M(conventional_1)       \
  M(conventional_db)      \
  M(proposed_2)           \
  M(pastor2009_1)         \
  M(interp_n)             \
  M(promp)                \
  M(contextual_dmp)

namespace furrow::generalize {

#define FURROW_DECLARE_METHOD(factory) std::unique_ptr<Method> factory();
FURROW_METHODS(FURROW_DECLARE_METHOD)
#undef FURROW_DECLARE_METHOD

namespace {

using Factory = std::unique_ptr<Method> (*)();
#define FURROW_METHOD_ENTRY(factory) factory,
constexpr Factory kFactories[] = {FURROW_METHODS(FURROW_METHOD_ENTRY)};
#undef FURROW_METHOD_ENTRY

/// Every method, made once, by id.
const std::map<std::string, std::unique_ptr<Method>>& registry() {
  static const auto* methods = [] {
    auto* m = new std::map<std::string, std::unique_ptr<Method>>;
    for (Factory f : kFactories) {
      std::unique_ptr<Method> method = f();
      const std::string id = method->id();
      m->emplace(id, std::move(method));
    }
    return m;
  }();
  return *methods;
}

}  // namespace

std::vector<std::string> method_ids() {
  std::vector<std::string> ids;
  for (Factory f : kFactories) ids.push_back(f()->id());
  return ids;
}

bool is_method(const std::string& id) { return registry().count(id) > 0; }

const Method& method(const std::string& id) {
  const auto& methods = registry();
  const auto it = methods.find(id);
  if (it != methods.end()) return *it->second;
  std::string valid;
  for (const std::string& m : method_ids()) valid += (valid.empty() ? "" : ", ") + m;
  throw Error("method: expected one of " + valid + ", got '" + id + "'");
}

std::unique_ptr<Method> make_method(const std::string& id) {
  method(id);  // throws for an unknown id
  for (Factory f : kFactories) {
    std::unique_ptr<Method> m = f();
    if (m->id() == id) return m;
  }
  return nullptr;  // unreachable
}

}  // namespace furrow::generalize
