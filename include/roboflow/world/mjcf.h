#pragma once

#include <array>
#include <initializer_list>
#include <list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace roboflow::world {

// A minimal MJCF element tree: what the world builders write and the composer
// serialises. Attribute order is kept, so equal inputs give equal text.
class Element {
 public:
  explicit Element(std::string tag) : tag_(std::move(tag)) {}

  const std::string& tag() const { return tag_; }
  Element& Set(std::string_view name, std::string value);
  Element& Set(std::string_view name, double value);
  Element& Set(std::string_view name, int value);
  Element& Set(std::string_view name, const char* value) { return Set(name, std::string(value)); }
  template <size_t N>
  Element& Set(std::string_view name, const std::array<double, N>& values);
  Element& Set(std::string_view name, std::initializer_list<double> values);

  // The attribute's value, or nullptr.
  const std::string* Get(std::string_view name) const;
  // Appends a child and returns it; children live in a list, so references
  // to earlier children stay valid.
  Element& Add(std::string tag);
  Element& Add(Element child);
  const std::list<Element>& children() const { return children_; }
  std::list<Element>& children() { return children_; }
  // The first child with this tag, or nullptr.
  Element* Child(std::string_view tag);

  // Indented XML text.
  std::string ToXml(int indent = 0) const;

 private:
  std::string tag_;
  std::vector<std::pair<std::string, std::string>> attributes_;
  std::list<Element> children_;
};

// A double written with the shortest text that reads back bit for bit.
std::string FormatNumber(double value);
std::string FormatNumbers(std::initializer_list<double> values);

template <size_t N>
Element& Element::Set(std::string_view name, const std::array<double, N>& values) {
  std::string text;
  for (size_t i = 0; i < N; ++i) {
    if (i > 0) text += ' ';
    text += FormatNumber(values[i]);
  }
  return Set(name, std::move(text));
}

}  // namespace roboflow::world
