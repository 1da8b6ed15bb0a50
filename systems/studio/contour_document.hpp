#pragma once
// The contour document (docs/contour-document.md): the skeleton that defines the shape, and its
// contour for other programs. JSON; written by temporary file and rename. Opening checks every
// field and names the file and the JSON pointer of the first fault; the contour is extracted
// again from the skeleton, so a document from another program cannot disagree with its shape.

#include <stdexcept>
#include <string>
#include <string_view>

#include "components/contour.hpp"
#include "components/skeleton.hpp"

namespace sks::contour {

class DocumentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ContourDocument {
  Skeleton skeleton;
  Contour contour;
};

// A document's text; `name` names it in messages.
ContourDocument parse_document(std::string_view json_text, const std::string& name);
// The same checks, the skeleton only: no contour extracted (a scene's `drawn` blocks, read at load).
Skeleton parse_document_skeleton(std::string_view json_text, const std::string& name);
// A skeleton with its contour extracted, as opening a document gives it.
ContourDocument with_contour(Skeleton skeleton);
std::string document_to_json(const ContourDocument& document);

ContourDocument open_document(const std::string& path);
void save_document(const ContourDocument& document, const std::string& path);

// One <path> per component (an outer loop with the holes inside it), even-odd fill, in canvas pixels.
std::string contour_to_svg(const Contour& contour, int width = 1280, int height = 720);
void export_svg(const Contour& contour, const std::string& path);

}  // namespace sks::contour
