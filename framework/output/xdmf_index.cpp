#include "framework/output/xdmf_index.hpp"

#include <cstdio>

namespace ispg {

namespace {

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string full_precision(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

/// A DataItem that points at dataset `dataset` (an absolute HDF5 path) of the step's file.
std::string data_item(const XdmfStep& step, const std::string& dataset, FieldType type, const std::string& indent) {
  const std::string n = std::to_string(step.num_particles);
  const std::string dimensions = type == FieldType::Vector ? n + " 3" : n;
  const std::string number_type = type == FieldType::Integer ? "Int" : "Float";
  return indent + "<DataItem Dimensions=\"" + dimensions + "\" NumberType=\"" + number_type +
         "\" Precision=\"8\" Format=\"HDF\">" + xml_escaped(step.hdf5_file) + ":" + xml_escaped(dataset) +
         "</DataItem>\n";
}

}  // namespace

std::string xdmf_field_dataset(const std::string& field) { return std::string(kXdmfFieldGroup) + "/" + field; }

std::string xdmf_document(const std::vector<XdmfStep>& steps) {
  std::string xml;
  xml += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  xml += "<Xdmf Version=\"3.0\">\n";
  xml += "  <Domain>\n";
  xml += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfStep& step : steps) {
    const std::string n = std::to_string(step.num_particles);
    xml += "      <Grid Name=\"step " + std::to_string(step.step) + "\" GridType=\"Uniform\">\n";
    xml += "        <Time Value=\"" + full_precision(step.time) + "\"/>\n";
    // Polyvertex with one node per element: every particle is its own point cell, so
    // ParaView can glyph or threshold particles directly. The connectivity is given
    // explicitly: ParaView's legacy XDMF reader makes it up, but its Xdmf3 reader
    // otherwise produces points without cells, which render as nothing.
    xml += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\" NodesPerElement=\"1\">\n";
    xml += data_item(step, kXdmfConnectivityDataset, FieldType::Integer, "          ");
    xml += "        </Topology>\n";
    xml += "        <Geometry GeometryType=\"XYZ\">\n";
    xml += data_item(step, xdmf_field_dataset("position"), FieldType::Vector, "          ");
    xml += "        </Geometry>\n";
    for (const XdmfField& field : step.fields) {
      const char* attribute_type = field.type == FieldType::Vector ? "Vector" : "Scalar";
      xml += "        <Attribute Name=\"" + xml_escaped(field.name) + "\" AttributeType=\"" + attribute_type +
             "\" Center=\"Node\">\n";
      xml += data_item(step, xdmf_field_dataset(field.name), field.type, "          ");
      xml += "        </Attribute>\n";
    }
    xml += "      </Grid>\n";
  }
  xml += "    </Grid>\n";
  xml += "  </Domain>\n";
  xml += "</Xdmf>\n";
  return xml;
}

}  // namespace ispg
