// The coordinate frame of the glTF exports: glTF's own (+Y up, metres; glTF 2.0 spec, section
// 3.4 "Coordinate System and Units") by default, or the model's coordinates as stored. The
// conversion is applied to the vertices themselves rather than put in a node transform: every
// viewer then shows the same numbers, and morph displacements need no second interpretation.
#pragma once
#include <stddef.h>

#include "model.h"
#include "text.h"

struct iq_frame {
  bool to_gltf;      // false: coordinates as stored
  bool z_up;         // rotate +Z up to +Y up: (x, y, z) -> (x, z, -y)
  double scale;      // metres per length unit applied (1 when kept or unknown)
  bool unit_known;   // the scale comes from the unit or from the caller, not a fallback of 1
};

// Returns metres per `unit` (mm, cm, m, um, km, in, ft and their spelled-out names, any
// case), or 0 when the unit is empty or not one of those.
double iq_metres_per_unit(const char* unit);

// Returns IQ_OK and the frame the export options ask for (NULL options: the defaults), or
// IQ_ERR_ARGUMENT for an enum value out of range or a metres_per_unit that is negative or not
// finite.
iq_status iq_frame_from_options(const iq_model* m, const iq_export_options* o, iq_frame* f);

// Maps n xyz triples in place into the frame: points and displacements (`scale` true) are
// rotated and scaled, unit directions such as normals (`scale` false) only rotated.
void iq_frame_apply(const iq_frame* f, float* v, size_t n, bool scale);

// Appends the JSON object describing the frame (for a node's "extras"): frame, length unit,
// metres per unit, the model's up axis and the matrix taking file coordinates back to the
// model's (column-major 4x4, as glTF writes matrices).
void iq_frame_json(const iq_frame* f, const iq_model* m, iq_text* t);
