#include "gltf_frame.h"

#include <math.h>
#include <string.h>

namespace {

struct UnitName {
  const char* name;
  double metres;
};

const UnitName kUnits[] = {
    {"m", 1},          {"metre", 1},         {"meter", 1},         {"metres", 1},
    {"meters", 1},     {"mm", 1e-3},         {"millimetre", 1e-3}, {"millimeter", 1e-3},
    {"millimetres", 1e-3}, {"millimeters", 1e-3}, {"cm", 1e-2},    {"centimetre", 1e-2},
    {"centimeter", 1e-2}, {"centimetres", 1e-2}, {"centimeters", 1e-2}, {"dm", 0.1},
    {"um", 1e-6},      {"micron", 1e-6},     {"microns", 1e-6},    {"km", 1e3},
    {"in", 0.0254},    {"inch", 0.0254},     {"inches", 0.0254},   {"ft", 0.3048},
    {"foot", 0.3048},  {"feet", 0.3048}};

// ASCII case-insensitive equality (the runtime links no locale-dependent tolower).
bool same_name(const char* a, const char* b) {
  for (; *a && *b; ++a, ++b) {
    char x = *a >= 'A' && *a <= 'Z' ? (char)(*a - 'A' + 'a') : *a;
    char y = *b >= 'A' && *b <= 'Z' ? (char)(*b - 'A' + 'a') : *b;
    if (x != y) return false;
  }
  return *a == *b;
}

// The value of an enum field of a caller's struct as a plain int (C may store any int in it,
// which C++ must not load as the enum type).
int enum_value(const void* field) {
  int v;
  memcpy(&v, field, sizeof v);
  return v;
}

}  // namespace

double iq_metres_per_unit(const char* unit) {
  if (!unit) return 0;
  if (!strcmp(unit, "\xC2\xB5m")) return 1e-6;  // "µm" in UTF-8
  for (const UnitName& u : kUnits)
    if (same_name(unit, u.name)) return u.metres;
  return 0;
}

iq_status iq_frame_from_options(const iq_model* m, const iq_export_options* o, iq_frame* f) {
  const int frame = o ? enum_value(&o->frame) : IQ_FRAME_GLTF;
  const int up = o ? enum_value(&o->model_up) : IQ_UP_Z;
  const double given = o ? o->metres_per_unit : 0;
  if ((frame != IQ_FRAME_GLTF && frame != IQ_FRAME_MODEL) || (up != IQ_UP_Z && up != IQ_UP_Y) ||
      !isfinite(given) || given < 0)
    return IQ_ERR_ARGUMENT;
  f->to_gltf = frame == IQ_FRAME_GLTF;
  f->z_up = f->to_gltf && up == IQ_UP_Z;
  const double from_unit = iq_metres_per_unit(m->length_unit);
  f->scale = !f->to_gltf ? 1 : given > 0 ? given : from_unit > 0 ? from_unit : 1;
  f->unit_known = !f->to_gltf || given > 0 || from_unit > 0;
  return IQ_OK;
}

void iq_frame_apply(const iq_frame* f, float* v, size_t n, bool scale) {
  if (!f->to_gltf) return;
  const float s = scale ? (float)f->scale : 1.0f;
  if (s == 1.0f && !f->z_up) return;
  for (size_t i = 0; i < n; ++i) {
    float* p = v + 3 * i;
    const float x = p[0], y = p[1], z = p[2];
    p[0] = s * x;
    p[1] = s * (f->z_up ? z : y);
    p[2] = s * (f->z_up ? -y : z);
  }
}

void iq_frame_json(const iq_frame* f, const iq_model* m, iq_text* t) {
  iq_text_printf(t, "{\"frame\":\"%s\",\"lengthUnit\":", f->to_gltf ? "glTF" : "model");
  iq_text_json_string(t, m->length_unit);
  if (!f->to_gltf) {
    iq_text_printf(t, ",\"note\":\"coordinates as stored in the ROM, in its length unit\"}");
    return;
  }
  iq_text_printf(t, ",\"metresPerUnit\":");
  iq_text_number(t, f->scale, 17);
  if (!f->unit_known)
    iq_text_printf(t, ",\"note\":\"the ROM states no known length unit: coordinates are not scaled\"");
  iq_text_printf(t, ",\"modelUpAxis\":\"%s\",\"toModelMatrix\":[", f->z_up ? "+Z" : "+Y");
  // Inverse of p_file = s R p_model, column-major. R maps (x, y, z) to (x, z, -y) when z_up.
  const double k = 1 / f->scale;
  const double r[9] = {1, 0, 0, 0, f->z_up ? 0 : 1.0, f->z_up ? 1.0 : 0, 0, f->z_up ? -1.0 : 0, f->z_up ? 0 : 1.0};
  for (int c = 0; c < 3; ++c) {
    for (int row = 0; row < 3; ++row) {
      iq_text_printf(t, "%s", c || row ? "," : "");
      iq_text_number(t, k * r[3 * c + row], 17);
    }
    iq_text_printf(t, ",0");
  }
  iq_text_printf(t, ",0,0,0,1]}");
}
