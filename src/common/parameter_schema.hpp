#pragma once
// The parameter schema of a config struct: each parameter declared once (a Spec, parameter_spec.hpp)
// and bound to the struct field that stores it; the field's member initializer is the default.
//
// Inputs : the declarations, one Schema<Config> per config type (control/controller_schema.cpp,
//          model/actuator_schema.cpp, plant/plant_options_schema.cpp), and a Config to act on.
// Outputs, for every user of parameters (file readers, validate(), the generated reference
//          docs/parameters.md, command-line overrides, fitting, a dashboard):
//   parameters()          enumerate: key, type, shape, unit, bounds, source, meaning
//   get / get_text        a value by dotted key ("sofc.gamma", "sofc.gamma[2]", "J1.motor.kt")
//   set / set_text        from a number, a list or text; every value bounds-checked
//   check                 every value's bounds, every list's size, the cross-field constraints
// Keys: a List element is "key[i]" (0-based; a broadcast list is expanded first), a PerJoint
//   value "J<n>.key" (n over the schema's joint labels). Errors: ParameterError naming the key,
//   the value and the bound. Standard library only.
#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>

#include "common/parameter_spec.hpp"

namespace armbench::params {

template <class Config>
struct Parameter {
  Spec spec;
  Type type = Type::Real;
  Shape shape = Shape::Scalar;
  std::function<std::vector<double>(const Config&)> get;         ///< 1 value, the list, or one per joint
  std::function<void(Config&, const std::vector<double>&)> set;  ///< the same sizes as get
  /// List: the sizes accepted for this config (e.g. {1, paper_joints}); empty: any size >= 1.
  std::function<std::vector<std::size_t>(const Config&)> sizes;
  /// PerJoint: whether joint j has this parameter (e.g. a screw lead: the prismatic joint only).
  std::function<bool(std::size_t)> applies = [](std::size_t) { return true; };
};

/// A rule across parameters, reported on `key` when it does not hold.
template <class Config>
struct Constraint {
  std::string key;
  std::string rule;  ///< "must lie in [rbfn.mu_min, rbfn.mu_max]"
  std::function<bool(const Config&, std::size_t joint)> holds;
  bool per_joint = false;  ///< checked for each joint (PerJoint schemas), key reported as "J<n>.key"
};

namespace detail {
template <class T>
constexpr Type type_of() {
  if constexpr (std::is_same_v<T, bool>)
    return Type::Boolean;
  else if constexpr (std::is_enum_v<T>)
    return Type::Choice;
  else if constexpr (std::is_integral_v<T>)
    return Type::Integer;
  else
    return Type::Real;
}
template <class T>
double to_double(const T& v) {
  if constexpr (std::is_enum_v<T>)
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(v));
  else
    return static_cast<double>(v);
}
template <class T>
T from_double(double v) {
  if constexpr (std::is_enum_v<T>)
    return static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
  else if constexpr (std::is_same_v<T, bool>)
    return v != 0.0;
  else
    return static_cast<T>(v);
}
template <auto... Members, class C>
auto& member(C& c) {
  return (c.*....*Members);
}
/// A list of `n` values from a shorter broadcast one (size 1, or a pattern repeated: the RBFN's pairs).
std::vector<double> expand(const std::vector<double>& v, std::size_t n);
}  // namespace detail

/// Binds a spec to the field cfg.*m1.*m2... (a double, integer, bool, enum or std::vector<double>).
template <class Config, auto... Members>
Parameter<Config> field(const Spec& spec, std::function<std::vector<std::size_t>(const Config&)> sizes = {}) {
  using T = std::remove_cvref_t<decltype(detail::member<Members...>(std::declval<Config&>()))>;
  Parameter<Config> p;
  p.spec = spec;
  if constexpr (std::is_same_v<T, std::vector<double>>) {
    p.shape = Shape::List;
    p.get = [](const Config& c) { return detail::member<Members...>(c); };
    p.set = [](Config& c, const std::vector<double>& v) { detail::member<Members...>(c) = v; };
    p.sizes = std::move(sizes);
  } else {
    p.type = detail::type_of<T>();
    p.get = [](const Config& c) { return std::vector<double>{detail::to_double(detail::member<Members...>(c))}; };
    p.set = [](Config& c, const std::vector<double>& v) {
      detail::member<Members...>(c) = detail::from_double<T>(v[0]);
    };
  }
  return p;
}

/// Binds a spec to the field entry.*m1.*m2... of every entry of Config = std::array<Entry, N>.
template <class Config, auto... Members>
Parameter<Config> per_joint_field(const Spec& spec, const std::function<bool(std::size_t)>& applies = {}) {
  using T = std::remove_cvref_t<decltype(detail::member<Members...>(std::declval<Config&>()[0]))>;
  Parameter<Config> p;
  p.spec = spec;
  p.type = detail::type_of<T>();
  p.shape = Shape::PerJoint;
  if (applies) p.applies = applies;
  p.get = [](const Config& c) {
    std::vector<double> out;
    out.reserve(c.size());
    for (const auto& entry : c) out.push_back(detail::to_double(detail::member<Members...>(entry)));
    return out;
  };
  p.set = [applies = p.applies](Config& c, const std::vector<double>& v) {
    for (std::size_t j = 0; j < c.size(); ++j)
      if (applies(j)) detail::member<Members...>(c[j]) = detail::from_double<T>(v[j]);
  };
  return p;
}

template <class Config>
class Schema {
 public:
  /// `joint_labels`: the names of the entries of a PerJoint schema ("J1".."J6"), static storage.
  explicit Schema(std::string_view name, std::span<const std::string_view> joint_labels = {})
      : name_(name), labels_(joint_labels) {}

  Schema& add(Parameter<Config> p) {
    parameters_.push_back(std::move(p));
    return *this;
  }
  Schema& constrain(Constraint<Config> c) {
    constraints_.push_back(std::move(c));
    return *this;
  }

  std::string_view name() const noexcept { return name_; }
  const std::vector<Parameter<Config>>& parameters() const noexcept { return parameters_; }
  const std::vector<Constraint<Config>>& constraints() const noexcept { return constraints_; }
  std::span<const std::string_view> joint_labels() const noexcept { return labels_; }

  const Parameter<Config>* find(std::string_view key) const {
    for (const auto& p : parameters_)
      if (p.spec.key == key) return &p;
    return nullptr;
  }
  /// The parameter and element a key names; ParameterError for an unknown key or a bad index.
  std::pair<const Parameter<Config>*, std::optional<std::size_t>> resolve(std::string_view key) const {
    KeyRef ref = parse_key(key, labels_);
    const Parameter<Config>* p = find(ref.key);
    if (p == nullptr) throw ParameterError(std::string(key), "", "unknown parameter of the " + std::string(name_));
    if (ref.element && p->shape == Shape::Scalar)
      throw ParameterError(std::string(key), "", "is a single value, not indexed");
    return {p, ref.element};
  }

  /// A single value: a Scalar, or one element of a List (expanded) or PerJoint.
  double get(const Config& c, std::string_view key) const {
    auto [p, element] = resolve(key);
    const std::vector<double> v = p->get(c);
    if (!element) {
      if (v.size() != 1) throw ParameterError(std::string(key), "", "holds several values; name one as key[i]");
      return v[0];
    }
    return element_of(*p, c, key, *element, v);
  }
  /// The value as text: "0.7", "[100, 10, 50, 10, 10]", "zero", "true".
  std::string get_text(const Config& c, std::string_view key) const {
    auto [p, element] = resolve(key);
    if (element) return format_value(get(c, key), p->type, p->spec.choices);
    const std::vector<double> v = p->get(c);
    if (p->shape == Shape::Scalar) return format_value(v[0], p->type, p->spec.choices);
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_value(v[i], p->type, p->spec.choices);
    return s + "]";
  }

  /// Sets one value (a Scalar, an element, or a whole List / all joints to one value), bounds-checked.
  void set(Config& c, std::string_view key, double value) const {
    auto [p, element] = resolve(key);
    check_value(key, value, p->type, p->spec);
    std::vector<double> v = p->get(c);
    if (!element) {
      v.assign(p->shape == Shape::List ? 1 : v.size(), value);
    } else {
      element_of(*p, c, key, *element, v);  // range check of the index
      if (p->shape == Shape::List) v = detail::expand(v, list_capacity(*p, c));
      v[*element] = value;
    }
    p->set(c, v);
  }
  /// Sets a whole List (or all joints of a PerJoint) from `values`, bounds-checked.
  void set(Config& c, std::string_view key, std::span<const double> values) const {
    auto [p, element] = resolve(key);
    if (element || values.size() == 1) {
      if (values.size() != 1) throw ParameterError(std::string(key), "", "expects one value");
      return set(c, key, values[0]);
    }
    if (p->shape == Shape::Scalar) throw ParameterError(std::string(key), "", "expects one value");
    if (p->shape == Shape::PerJoint && values.size() != labels_.size())
      throw ParameterError(std::string(key), "", "expects 1 or " + std::to_string(labels_.size()) + " values");
    for (std::size_t i = 0; i < values.size(); ++i)
      check_value(std::string(key) + "[" + std::to_string(i) + "]", values[i], p->type, p->spec);
    p->set(c, std::vector<double>(values.begin(), values.end()));
  }
  /// Text: a number, true/false, a choice name, or a list "[1, 2, 3]" / "1,2,3".
  void set_text(Config& c, std::string_view key, std::string_view text) const {
    auto [p, element] = resolve(key);
    if (p->type == Type::Real && !element && p->shape != Shape::Scalar) {
      const auto list = parse_number_list(text);
      if (!list) throw ParameterError(std::string(key), std::string(text), "expected a number or a list of numbers");
      return set(c, key, std::span<const double>(*list));
    }
    set(c, key, parse_value(key, text, p->type, p->spec.choices));
  }

  /// Bounds, list sizes and constraints of the parameters `include` accepts (all when empty).
  /// A group's constraints are checked right after its last parameter (so that paper_joints is
  /// checked before the list sizes that depend on it).
  void check(const Config& c, const std::function<bool(const Parameter<Config>&)>& include = {}) const {
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
      const Parameter<Config>& p = parameters_[i];
      if (include && !include(p)) continue;
      check_parameter(p, c);
      const std::string_view group = group_of(p.spec.key);
      if (i + 1 < parameters_.size() && group_of(parameters_[i + 1].spec.key) == group) continue;
      for (const auto& r : constraints_)
        if (group_of(r.key) == group) check_constraint(r, c);
    }
  }
  static std::string_view group_of(std::string_view key) noexcept { return key.substr(0, key.find('.')); }

 private:
  std::size_t list_capacity(const Parameter<Config>& p, const Config& c) const {
    std::size_t n = p.get(c).size();
    if (p.sizes)
      for (std::size_t s : p.sizes(c)) n = std::max(n, s);
    return n;
  }
  double element_of(const Parameter<Config>& p, const Config& c, std::string_view key, std::size_t i,
                    const std::vector<double>& v) const {
    const std::size_t n = p.shape == Shape::List ? list_capacity(p, c) : v.size();
    if (i >= n || (p.shape == Shape::PerJoint && !p.applies(i)))
      throw ParameterError(std::string(key), "", "no such element (" + std::to_string(n) + " values)");
    return p.shape == Shape::List ? detail::expand(v, n)[i] : v[i];
  }
  std::string element_key(const Parameter<Config>& p, std::size_t i) const {
    if (p.shape == Shape::PerJoint) return std::string(labels_[i]) + "." + std::string(p.spec.key);
    if (p.shape == Shape::List) return std::string(p.spec.key) + "[" + std::to_string(i) + "]";
    return std::string(p.spec.key);
  }
  void check_parameter(const Parameter<Config>& p, const Config& c) const {
    const std::vector<double> v = p.get(c);
    if (p.shape == Shape::List) check_list_size(p, c, v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      if (p.shape != Shape::PerJoint || p.applies(i)) check_value(element_key(p, i), v[i], p.type, p.spec);
  }
  void check_list_size(const Parameter<Config>& p, const Config& c, std::size_t size) const {
    const std::vector<std::size_t> ok = p.sizes ? p.sizes(c) : std::vector<std::size_t>{};
    if (size >= 1 && (ok.empty() || std::find(ok.begin(), ok.end(), size) != ok.end())) return;
    std::string list;
    for (std::size_t i = 0; i < ok.size(); ++i)
      list += (i == 0 ? "" : (i + 1 == ok.size() ? " or " : ", ")) + std::to_string(ok[i]);
    throw ParameterError(
        std::string(p.spec.key), format_number(static_cast<double>(size)),
        "needs " + (list.empty() ? std::string("at least 1") : list) + " values, has " + std::to_string(size));
  }
  void check_constraint(const Constraint<Config>& r, const Config& c) const {
    const std::size_t joints = r.per_joint ? labels_.size() : 1;
    for (std::size_t j = 0; j < joints; ++j) {
      if (r.holds(c, j)) continue;
      const std::string key = r.per_joint ? std::string(labels_[j]) + "." + r.key : r.key;
      throw ParameterError(key, value_text(r.key, c, j), r.rule);
    }
  }
  std::string value_text(std::string_view key, const Config& c, std::size_t j) const {
    const Parameter<Config>* p = find(key);
    if (p == nullptr) return "";
    const std::vector<double> v = p->get(c);
    return v.size() == 1 ? format_value(v[0], p->type, p->spec.choices)
                         : (j < v.size() ? format_value(v[j], p->type, p->spec.choices) : "");
  }

  std::string_view name_;
  std::span<const std::string_view> labels_;
  std::vector<Parameter<Config>> parameters_;
  std::vector<Constraint<Config>> constraints_;
};

}  // namespace armbench::params
