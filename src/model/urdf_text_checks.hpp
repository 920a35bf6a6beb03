#pragma once
// Checks on a URDF's text before urdfdom parses it, for what urdfdom cannot be trusted with:
//   check_xml_depth     element nesting beyond max_depth would overflow the stack of urdfdom's
//                       recursive XML parser (TinyXML): refused with the line where it happens;
//   check_mass_values   every <mass value="..."> is a finite number: urdfdom reads "nan" or
//                       "1e999" as a mass of 0, which would be reported as a massless link;
//   check_joint_graph   the joints form a tree: no link is the <child> of two joints and following
//                       <parent> links never comes back (urdfdom builds a reference cycle of its
//                       links for a loop, which it leaks when it then rejects the file, and a loop
//                       it accepts would make the loader walk the tree forever).
// Input : the file's text and its path (for the errors). Output: nothing, or a ConfigError naming
//         the file, the line and (masses) the field link[<name>]/inertial/mass and the value.
#include <string>

namespace armbench::model {

void check_xml_depth(const std::string& text, const std::string& path, int max_depth);
void check_mass_values(const std::string& text, const std::string& path);
void check_joint_graph(const std::string& text, const std::string& path);

}  // namespace armbench::model
