// Loads a URDF the way ROS tools do (kdl_parser::treeFromFile, which warns through rosconsole
// on stderr about what KDL cannot represent, e.g. an inertia on the root link) and checks what
// urdfdom / KDL consumers would otherwise get wrong.
//
// Usage : urdf_kdl_check FILE.urdf
// Output: one line per finding on stderr ("material 'x' defined twice: ..."), a summary line on
//         stdout ("kdl: N segments, M movable joints, root base_link").
// Exit  : 0 when kdl_parser builds the tree and every material name has a single colour; 1
//         otherwise. The ctest also fails on any rosconsole WARN / ERROR line (kdl_parser's own
//         warnings), so a warning is a failure even though kdl_parser returns success.
#include <tinyxml2.h>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <cstdio>
#include <map>
#include <string>

namespace {

/// Every <material name="..."> with a <color rgba="..."/>, anywhere in the file; a name seen with
/// two different colours is reported (urdfdom keeps the first, so both parts get its colour).
int check_materials(const char* path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path) != tinyxml2::XML_SUCCESS) {
    std::fprintf(stderr, "%s: not readable XML\n", path);
    return 1;
  }
  std::map<std::string, std::string> colour_of;
  int findings = 0;
  auto visit = [&](auto&& self, const tinyxml2::XMLElement* e) -> void {
    for (; e != nullptr; e = e->NextSiblingElement()) {
      const char* name = e->Attribute("name");
      const tinyxml2::XMLElement* color = e->FirstChildElement("color");
      if (std::string(e->Name()) == "material" && name != nullptr && color != nullptr && color->Attribute("rgba")) {
        const std::string rgba = color->Attribute("rgba");
        const auto [it, inserted] = colour_of.emplace(name, rgba);
        if (!inserted && it->second != rgba) {
          std::fprintf(stderr, "%s:%d: material '%s' defined twice: rgba '%s' and '%s'\n", path, e->GetLineNum(), name,
                       it->second.c_str(), rgba.c_str());
          ++findings;
        }
      }
      self(self, e->FirstChildElement());
    }
  };
  visit(visit, doc.RootElement());
  return findings == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: urdf_kdl_check FILE.urdf\n");
    return 2;
  }
  KDL::Tree tree;
  if (!kdl_parser::treeFromFile(argv[1], tree)) {
    std::fprintf(stderr, "%s: kdl_parser could not build a KDL tree\n", argv[1]);
    return 1;
  }
  std::printf("kdl: %u segments, %u movable joints, root %s\n", tree.getNrOfSegments(), tree.getNrOfJoints(),
              tree.getRootSegment()->first.c_str());
  return check_materials(argv[1]);
}
