#include "roboflow/world/mjcf.h"

#include <cmath>

#include <fmt/format.h>

namespace roboflow::world {
namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string FormatNumber(double value) {
  // -0 and tiny rounding residues read badly in a model file; they are zero.
  if (std::abs(value) < 1e-12) return "0";
  return fmt::format("{}", value);
}

std::string FormatNumbers(std::initializer_list<double> values) {
  std::string text;
  for (double value : values) {
    if (!text.empty()) text += ' ';
    text += FormatNumber(value);
  }
  return text;
}

Element& Element::Set(std::string_view name, std::string value) {
  for (auto& [key, existing] : attributes_) {
    if (key == name) {
      existing = std::move(value);
      return *this;
    }
  }
  attributes_.emplace_back(std::string(name), std::move(value));
  return *this;
}

Element& Element::Set(std::string_view name, double value) { return Set(name, FormatNumber(value)); }
Element& Element::Set(std::string_view name, int value) { return Set(name, std::to_string(value)); }
Element& Element::Set(std::string_view name, std::initializer_list<double> values) {
  return Set(name, FormatNumbers(values));
}

const std::string* Element::Get(std::string_view name) const {
  for (const auto& [key, value] : attributes_) {
    if (key == name) return &value;
  }
  return nullptr;
}

Element& Element::Add(std::string tag) { return Add(Element(std::move(tag))); }

Element& Element::Add(Element child) {
  children_.push_back(std::move(child));
  return children_.back();
}

Element* Element::Child(std::string_view tag) {
  for (Element& child : children_) {
    if (child.tag_ == tag) return &child;
  }
  return nullptr;
}

std::string Element::ToXml(int indent) const {
  const std::string pad(static_cast<size_t>(indent) * 2, ' ');
  std::string out = pad + "<" + tag_;
  for (const auto& [key, value] : attributes_) out += fmt::format(" {}=\"{}\"", key, Escape(value));
  if (children_.empty()) return out + "/>\n";
  out += ">\n";
  for (const Element& child : children_) out += child.ToXml(indent + 1);
  return out + pad + "</" + tag_ + ">\n";
}

}  // namespace roboflow::world
