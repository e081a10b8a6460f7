#include "robot/urdf_xml.hpp"

#include <tinyxml.h>

#include <map>
#include <set>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/utf8.hpp"
#include "core/xml_depth.hpp"

namespace dp {
namespace {

std::string at_line(const TiXmlNode *node) { return "line " + std::to_string(node->Row()); }

std::string quote(const std::string &s) { return "'" + s + "'"; }

bool is_xacro(const TiXmlElement *e) { return std::string(e->Value()).rfind("xacro:", 0) == 0; }

// Removes xacro:* elements at any depth; returns their names (with duplicates).
void strip_xacro(TiXmlElement *parent, std::vector<std::string> &removed) {
  TiXmlElement *e = parent->FirstChildElement();
  while (e) {
    TiXmlElement *next = e->NextSiblingElement();
    if (is_xacro(e)) {
      removed.push_back(e->Value());
      parent->RemoveChild(e);
    } else {
      strip_xacro(e, removed);
    }
    e = next;
  }
}

// A ${...} or $(...) left in an attribute means the file was never run through xacro;
// urdfdom would fail on it with a message that does not say so.
void reject_xacro_expressions(const TiXmlElement *e, const std::string &source) {
  for (const TiXmlAttribute *a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string v = a->Value();
    if (v.find("${") != std::string::npos || v.find("$(") != std::string::npos)
      throw Error(DP_ERR_PARSE, source + ": " + at_line(e) + ": attribute " + quote(a->Name()) +
                                    " of <" + e->Value() + "> holds the xacro expression " +
                                    quote(v) + "; expand the file with xacro first");
  }
  for (const TiXmlElement *c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    reject_xacro_expressions(c, source);
}

std::string required_name(const TiXmlElement *e, const std::string &what,
                          const std::string &source) {
  const char *name = e->Attribute("name");
  if (!name || !*name)
    throw Error(DP_ERR_PARSE, source + ": " + at_line(e) + ": <" + what + "> has no name");
  return name;
}

// The link attribute of <parent> or <child> inside a joint.
std::string joint_end(const TiXmlElement *joint, const char *tag, const std::string &jname,
                      const std::string &source) {
  const TiXmlElement *e = joint->FirstChildElement(tag);
  const char *link = e ? e->Attribute("link") : nullptr;
  if (!link || !*link)
    throw Error(DP_ERR_PARSE, source + ": " + at_line(joint) + ": joint " + quote(jname) +
                                  " has no <" + tag + " link=\"...\"/>");
  return link;
}

struct JointInfo {
  std::string name, parent, child, mimic;
  int row = 0;
};

// With at most one parent per link, links not reachable from the root lie on a cycle;
// follow parents from one of them to print it.
void check_tree(const std::vector<std::string> &links, const std::vector<JointInfo> &joints,
                const std::string &source) {
  std::map<std::string, const JointInfo *> parent_of;
  std::map<std::string, std::vector<const JointInfo *>> children;
  for (const JointInfo &j : joints) {
    if (j.parent == j.child)
      throw Error(DP_ERR_PARSE, source + ": line " + std::to_string(j.row) + ": joint " +
                                    quote(j.name) + " connects link " + quote(j.child) +
                                    " to itself");
    auto [it, fresh] = parent_of.emplace(j.child, &j);
    if (!fresh)
      throw Error(DP_ERR_PARSE, source + ": link " + quote(j.child) +
                                    " is the child of two joints, " + quote(it->second->name) +
                                    " and " + quote(j.name) + "; a URDF must be a tree");
    children[j.parent].push_back(&j);
  }
  std::vector<std::string> roots;
  for (const std::string &l : links)
    if (!parent_of.count(l)) roots.push_back(l);
  if (roots.size() > 1) {
    std::string list;
    for (size_t i = 0; i < roots.size() && i < 5; ++i) list += (i ? ", " : "") + quote(roots[i]);
    if (roots.size() > 5) list += ", ...";
    throw Error(DP_ERR_PARSE, source + ": " + std::to_string(roots.size()) + " root links (" +
                                  list + "); every link but one must be the child of a joint");
  }
  std::set<std::string> reached;
  std::vector<std::string> stack(roots.begin(), roots.end());
  while (!stack.empty()) {
    const std::string l = stack.back();
    stack.pop_back();
    reached.insert(l);
    for (const JointInfo *j : children[l]) stack.push_back(j->child);
  }
  for (const std::string &l : links) {
    if (reached.count(l)) continue;
    std::string cycle = quote(l);
    std::set<std::string> seen{l};
    std::string at = l;
    for (;;) {
      const JointInfo *j = parent_of.at(at);
      cycle += " <-(" + j->name + ")- " + quote(j->parent);
      at = j->parent;
      if (!seen.insert(at).second) break;
    }
    throw Error(DP_ERR_PARSE,
                source + ": the joints form a cycle: " + cycle + "; a URDF must be a tree");
  }
}

void check_mimics(const std::vector<JointInfo> &joints, const std::string &source) {
  std::map<std::string, const JointInfo *> by_name;
  for (const JointInfo &j : joints) by_name[j.name] = &j;
  for (const JointInfo &j : joints) {
    if (j.mimic.empty()) continue;
    const auto it = by_name.find(j.mimic);
    if (it == by_name.end())
      throw Error(DP_ERR_PARSE, source + ": line " + std::to_string(j.row) + ": joint " +
                                    quote(j.name) + " mimics joint " + quote(j.mimic) +
                                    ", which is not defined");
    if (it->second == &j)
      throw Error(DP_ERR_PARSE, source + ": joint " + quote(j.name) + " mimics itself");
    if (!it->second->mimic.empty())
      throw Error(DP_ERR_PARSE, source + ": joint " + quote(j.name) + " mimics " + quote(j.mimic) +
                                    ", which itself mimics " + quote(it->second->mimic) +
                                    "; make both follow the leading joint");
  }
}

}  // namespace

UrdfXml check_urdf_xml(const std::string &xml, const std::string &source) {
  require_utf8(xml, source);
  require_xml_depth(xml, source);
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error())
    throw Error(DP_ERR_PARSE, source + ": XML error at line " + std::to_string(doc.ErrorRow()) +
                                  ", column " + std::to_string(doc.ErrorCol()) + ": " +
                                  doc.ErrorDesc());
  TiXmlElement *robot = doc.RootElement();
  require(robot != nullptr, DP_ERR_PARSE, source + ": the document has no element");
  require(std::string(robot->Value()) == "robot", DP_ERR_PARSE,
          source + ": the root element is <" + std::string(robot->Value()) +
              ">; a URDF starts with <robot>");

  UrdfXml out;
  std::vector<std::string> removed;
  strip_xacro(robot, removed);
  out.skipped_xacro = removed.size();
  if (!removed.empty()) {
    std::set<std::string> kinds(removed.begin(), removed.end());
    std::string list;
    for (const std::string &k : kinds) list += (list.empty() ? "" : ", ") + k;
    log(DP_LOG_WARNING, source + ": skipped " + std::to_string(removed.size()) +
                            " xacro element(s) (" + list +
                            ") that xacro did not expand; the model is read without them");
  }
  reject_xacro_expressions(robot, source);

  std::map<std::string, int> link_rows;
  for (const TiXmlElement *e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const std::string name = required_name(e, "link", source);
    const auto [it, fresh] = link_rows.emplace(name, e->Row());
    if (!fresh)
      throw Error(DP_ERR_PARSE, source + ": link " + quote(name) + " is defined twice (lines " +
                                    std::to_string(it->second) + " and " +
                                    std::to_string(e->Row()) + ")");
    out.link_names.push_back(name);
  }
  require(!out.link_names.empty(), DP_ERR_PARSE, source + ": the robot has no <link>");

  std::vector<JointInfo> joints;
  std::map<std::string, int> joint_rows;
  for (const TiXmlElement *e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    JointInfo j;
    j.name = required_name(e, "joint", source);
    j.row = e->Row();
    const auto [it, fresh] = joint_rows.emplace(j.name, j.row);
    if (!fresh)
      throw Error(DP_ERR_PARSE, source + ": joint " + quote(j.name) + " is defined twice (lines " +
                                    std::to_string(it->second) + " and " + std::to_string(j.row) +
                                    ")");
    j.parent = joint_end(e, "parent", j.name, source);
    j.child = joint_end(e, "child", j.name, source);
    for (const std::string *end : {&j.parent, &j.child})
      if (!link_rows.count(*end))
        throw Error(DP_ERR_PARSE, source + ": " + at_line(e) + ": joint " + quote(j.name) +
                                      " names " + (end == &j.parent ? "parent" : "child") +
                                      " link " + quote(*end) + ", which is not defined");
    if (const TiXmlElement *m = e->FirstChildElement("mimic")) {
      const char *leader = m->Attribute("joint");
      require(leader && *leader, DP_ERR_PARSE,
              source + ": " + at_line(m) + ": <mimic> of joint " + quote(j.name) +
                  " has no joint attribute");
      j.mimic = leader;
    }
    out.joint_names.push_back(j.name);
    joints.push_back(j);
  }
  check_tree(out.link_names, joints, source);
  check_mimics(joints, source);

  TiXmlPrinter printer;
  doc.Accept(&printer);
  out.cleaned = printer.CStr();
  return out;
}

}  // namespace dp
