// CML (Chemical Markup Language) through pugixml: the first atomArray of the document
// (`atom` children with id, elementType and x3/y3/z3, or x2/y2 with z = 0; or the array form with
// space-separated atomID/elementType/x3/y3/z3 attributes on atomArray itself) and the bondArray
// of the same molecule (`bond` with atomRefs2="a1 a2" and order 1/2/3/S/D/T/A). Namespace
// prefixes are ignored. Errors carry the line of the offending element (XML offsets -> lines).
#include <algorithm>
#include <cstring>
#include <pugixml.hpp>
#include <string>
#include <unordered_map>

#include "jcf/molecule/elements.hpp"
#include "text_util.hpp"

namespace jcf::molecule::detail {
namespace {

std::string_view localName(const pugi::xml_node& node) {
  std::string_view name = node.name();
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

pugi::xml_node findFirst(const pugi::xml_node& root, std::string_view name) {
  for (pugi::xml_node child = root.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    if (localName(child) == name) return child;
  }
  // Breadth before depth would cost a queue; an explicit stack keeps deep documents from
  // overflowing the call stack.
  std::vector<pugi::xml_node> stack;
  for (pugi::xml_node child = root.last_child(); child; child = child.previous_sibling()) {
    if (child.type() == pugi::node_element) stack.push_back(child);
  }
  while (!stack.empty()) {
    const pugi::xml_node node = stack.back();
    stack.pop_back();
    if (localName(node) == name) return node;
    for (pugi::xml_node child = node.last_child(); child; child = child.previous_sibling()) {
      if (child.type() == pugi::node_element) stack.push_back(child);
    }
  }
  return {};
}

pugi::xml_node childNamed(const pugi::xml_node& parent, std::string_view name) {
  for (pugi::xml_node child = parent.first_child(); child; child = child.next_sibling()) {
    if (child.type() == pugi::node_element && localName(child) == name) return child;
  }
  return {};
}

pugi::xml_attribute attribute(const pugi::xml_node& node, std::string_view name) {
  for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute()) {
    std::string_view n = a.name();
    const std::size_t colon = n.find(':');
    if (colon != std::string_view::npos) n = n.substr(colon + 1);
    if (n == name) return a;
  }
  return {};
}

std::size_t lineOf(std::string_view text, std::ptrdiff_t offset) {
  if (offset < 0) return 1;
  const auto end = std::min(static_cast<std::size_t>(offset), text.size());
  return 1 + static_cast<std::size_t>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

std::uint8_t bondOrder(std::string_view order) {
  order = trim(order);
  if (order == "2" || order == "D" || order == "d") return 2;
  if (order == "3" || order == "T" || order == "t") return 3;
  if (order == "A" || order == "a" || order == "1.5") return kAromaticBond;
  return 1;
}

}  // namespace

ReadResult readCml(std::string_view text, const std::string& file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  if (!parsed) {
    return fail(file, lineOf(text, parsed.offset),
                std::string("XML error: ") + parsed.description() +
                    "; fix the markup (a CML file must be well-formed XML)");
  }
  const pugi::xml_node atomArray = findFirst(doc, "atomArray");
  if (!atomArray) {
    return fail(file, 1, "no atomArray element; a CML molecule lists its atoms in <atomArray>");
  }
  const auto line = [&](const pugi::xml_node& node) { return lineOf(text, node.offset_debug()); };
  const pugi::xml_node moleculeNode = atomArray.parent();

  Molecule molecule;
  molecule.bondsFromFile = true;
  if (const pugi::xml_node nameNode = childNamed(moleculeNode, "name")) {
    molecule.name = std::string(trim(nameNode.child_value()));
  }
  if (molecule.name.empty())
    molecule.name = std::string(trim(attribute(moleculeNode, "title").value()));
  if (molecule.name.empty())
    molecule.name = std::string(trim(attribute(moleculeNode, "id").value()));

  std::unordered_map<std::string, std::uint32_t> ids;
  const auto addAtom = [&](const pugi::xml_node& at, std::string_view id, std::string_view type,
                           std::string_view xs[3], bool has3d) -> std::string {
    if (molecule.atoms.size() >= kMaxAtoms) {
      return "more than " + std::to_string(kMaxAtoms) + " atoms; split the structure";
    }
    Atom atom{};
    if (type.empty()) return "atom " + quote(id) + " has no elementType; add elementType=\"C\"";
    if (!resolveElement(type, atom.element)) {
      return "unknown elementType " + quote(type) +
             "; use a periodic-table symbol (C, Cl, ...) or Xx for a dummy atom";
    }
    float* coords[3] = {&atom.x, &atom.y, &atom.z};
    const char* names[3] = {has3d ? "x3" : "x2", has3d ? "y3" : "y2", "z3"};
    for (int k = 0; k < (has3d ? 3 : 2); ++k) {
      if (!parseFloat(xs[k], *coords[k])) {
        return std::string("atom ") + quote(id) + " " + names[k] + " " + quote(xs[k]) +
               " is not a finite number; write it like 1.234";
      }
    }
    if (!id.empty() &&
        !ids.emplace(std::string(id), static_cast<std::uint32_t>(molecule.atoms.size())).second) {
      return "atom id " + quote(id) + " is used twice; atom ids must be unique";
    }
    (void)at;
    molecule.atoms.push_back(atom);
    return {};
  };

  bool anyAtomChild = false;
  for (pugi::xml_node at = atomArray.first_child(); at; at = at.next_sibling()) {
    if (at.type() != pugi::node_element || localName(at) != "atom") continue;
    anyAtomChild = true;
    std::string_view xs[3];
    bool has3d = attribute(at, "x3") && attribute(at, "y3") && attribute(at, "z3");
    if (has3d) {
      xs[0] = attribute(at, "x3").value();
      xs[1] = attribute(at, "y3").value();
      xs[2] = attribute(at, "z3").value();
    } else if (attribute(at, "x2") && attribute(at, "y2")) {
      xs[0] = attribute(at, "x2").value();
      xs[1] = attribute(at, "y2").value();
    } else {
      return fail(file, line(at),
                  "atom " + quote(attribute(at, "id").value()) +
                      " has no coordinates; give x3, y3, z3 (or x2, y2) attributes");
    }
    const std::string error = addAtom(at, attribute(at, "id").value(),
                                      trim(attribute(at, "elementType").value()), xs, has3d);
    if (!error.empty()) return fail(file, line(at), error);
  }
  if (!anyAtomChild && attribute(atomArray, "elementType")) {
    // Array form: parallel space-separated lists.
    const std::vector<std::string_view> types =
        splitWords(attribute(atomArray, "elementType").value());
    const std::vector<std::string_view> idList = splitWords(attribute(atomArray, "atomID").value());
    const bool has3d =
        attribute(atomArray, "x3") && attribute(atomArray, "y3") && attribute(atomArray, "z3");
    const char* keys[3] = {has3d ? "x3" : "x2", has3d ? "y3" : "y2", "z3"};
    std::vector<std::string_view> lists[3];
    for (int k = 0; k < (has3d ? 3 : 2); ++k)
      lists[k] = splitWords(attribute(atomArray, keys[k]).value());
    for (int k = 0; k < (has3d ? 3 : 2); ++k) {
      if (lists[k].size() != types.size()) {
        return fail(file, line(atomArray),
                    std::string("atomArray lists ") + std::to_string(types.size()) +
                        " elementTypes but " + std::to_string(lists[k].size()) + " " + keys[k] +
                        " values; give one coordinate per atom");
      }
    }
    if (!idList.empty() && idList.size() != types.size()) {
      return fail(file, line(atomArray),
                  "atomArray lists " + std::to_string(types.size()) + " elementTypes but " +
                      std::to_string(idList.size()) + " atomIDs; give one id per atom");
    }
    for (std::size_t i = 0; i < types.size(); ++i) {
      std::string_view xs[3];
      for (int k = 0; k < (has3d ? 3 : 2); ++k) xs[k] = lists[k][i];
      const std::string error =
          addAtom(atomArray, idList.empty() ? std::string_view{} : idList[i], types[i], xs, has3d);
      if (!error.empty()) return fail(file, line(atomArray), error);
    }
  }
  if (molecule.atoms.empty()) {
    return fail(file, line(atomArray), "atomArray has no atoms; add <atom> elements");
  }

  const pugi::xml_node bondArray = childNamed(moleculeNode, "bondArray");
  for (pugi::xml_node bond = bondArray.first_child(); bond; bond = bond.next_sibling()) {
    if (bond.type() != pugi::node_element || localName(bond) != "bond") continue;
    const std::vector<std::string_view> refs = splitWords(attribute(bond, "atomRefs2").value());
    if (refs.size() != 2) {
      return fail(file, line(bond),
                  "bond atomRefs2 " + quote(attribute(bond, "atomRefs2").value()) +
                      " does not name two atoms; write atomRefs2=\"a1 a2\"");
    }
    std::uint32_t ends[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      auto it = ids.find(std::string(refs[static_cast<std::size_t>(k)]));
      if (it == ids.end()) {
        return fail(file, line(bond),
                    "bond atomRefs2 names atom " + quote(refs[static_cast<std::size_t>(k)]) +
                        ", which no <atom id=...> defines; fix the reference or add the atom");
      }
      ends[k] = it->second;
    }
    if (ends[0] == ends[1]) {
      return fail(file, line(bond), "bond joins atom " + quote(refs[0]) + " to itself; remove it");
    }
    molecule.bonds.push_back(Bond{ends[0], ends[1], bondOrder(attribute(bond, "order").value())});
  }
  ReadResult result;
  result.molecule = std::move(molecule);
  return result;
}

}  // namespace jcf::molecule::detail
