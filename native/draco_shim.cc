// sinew's C interface to Google's Draco decoder (third_party/draco, decoder sources only).
// Every function checks its arguments and writes only inside the buffers it is given; the
// Rust side (src/scene/draco.rs) sizes those buffers from the counts asked for first and has
// already bounded the counts by the file's accessors. No C++ exception crosses this boundary.
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "draco/compression/decode.h"
#include "draco/core/decoder_buffer.h"
#include "draco/mesh/mesh.h"

struct SinewDraco {
  std::unique_ptr<draco::Mesh> mesh;
};

static void copy_message(const std::string &m, char *msg, size_t msg_len) {
  if (msg == nullptr || msg_len == 0) return;
  size_t n = m.size() < msg_len - 1 ? m.size() : msg_len - 1;
  std::memcpy(msg, m.data(), n);
  msg[n] = 0;
}

template <typename T>
static int write_values(const draco::PointAttribute &a, uint32_t points, uint8_t *out, size_t out_len) {
  const size_t comps = a.num_components();
  if (comps == 0 || comps > 16) return 1;
  if (out_len / (comps * sizeof(T)) < points) return 1;
  T value[16];
  for (draco::PointIndex p(0); p < points; ++p) {
    const draco::AttributeValueIndex v = a.mapped_index(p);
    if (v.value() >= a.size()) return 2;
    if (!a.ConvertValue<T>(v, static_cast<int8_t>(comps), value)) return 2;
    std::memcpy(out + static_cast<size_t>(p.value()) * comps * sizeof(T), value, comps * sizeof(T));
  }
  return 0;
}

extern "C" {

// Decodes one Draco mesh. Null on failure, with Draco's reason in `msg`.
SinewDraco *sinew_draco_decode(const uint8_t *data, size_t len, char *msg, size_t msg_len) {
  try {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char *>(data), len);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) {
      copy_message(decoded.status().error_msg_string(), msg, msg_len);
      return nullptr;
    }
    auto out = new SinewDraco();
    out->mesh = std::move(decoded).value();
    if (!out->mesh) {
      delete out;
      copy_message("no mesh decoded", msg, msg_len);
      return nullptr;
    }
    return out;
  } catch (const std::bad_alloc &) {
    copy_message("out of memory while decoding", msg, msg_len);
  } catch (const std::exception &e) {
    copy_message(e.what(), msg, msg_len);
  } catch (...) {
    copy_message("unknown C++ exception", msg, msg_len);
  }
  return nullptr;
}

void sinew_draco_free(SinewDraco *m) { delete m; }

uint32_t sinew_draco_num_points(const SinewDraco *m) { return m ? m->mesh->num_points() : 0; }

uint32_t sinew_draco_num_faces(const SinewDraco *m) { return m ? m->mesh->num_faces() : 0; }

// Writes the faces' point ids, 3 per face, into `out` (room for `out_len` values).
// Returns 0 on success, 1 when `out` is too small.
int sinew_draco_faces(const SinewDraco *m, uint32_t *out, size_t out_len) {
  if (!m || !out) return 1;
  const draco::Mesh &mesh = *m->mesh;
  const size_t n = mesh.num_faces();
  if (out_len / 3 < n) return 1;
  for (draco::FaceIndex f(0); f < n; ++f) {
    const auto &face = mesh.face(f);
    for (int c = 0; c < 3; ++c) out[3 * f.value() + c] = face[c].value();
  }
  return 0;
}

// The attribute with Draco unique id `id`: 1 and its component count, Draco data type and
// normalized flag when it exists, else 0.
int sinew_draco_attribute(const SinewDraco *m, uint32_t id, int *components, int *data_type,
                          int *normalized) {
  if (!m) return 0;
  const draco::PointAttribute *a = m->mesh->GetAttributeByUniqueId(id);
  if (!a) return 0;
  *components = a->num_components();
  *data_type = static_cast<int>(a->data_type());
  *normalized = a->normalized() ? 1 : 0;
  return 1;
}

// Writes attribute `id`'s values for every point, in its own data type, tightly packed.
// Returns 0 on success, 1 when `out` is too small or the attribute is missing, 2 when a
// value cannot be read.
int sinew_draco_attribute_values(const SinewDraco *m, uint32_t id, uint8_t *out, size_t out_len) {
  if (!m || !out) return 1;
  const draco::PointAttribute *a = m->mesh->GetAttributeByUniqueId(id);
  if (!a) return 1;
  const uint32_t n = m->mesh->num_points();
  switch (a->data_type()) {
    case draco::DT_INT8: return write_values<int8_t>(*a, n, out, out_len);
    case draco::DT_UINT8: return write_values<uint8_t>(*a, n, out, out_len);
    case draco::DT_INT16: return write_values<int16_t>(*a, n, out, out_len);
    case draco::DT_UINT16: return write_values<uint16_t>(*a, n, out, out_len);
    case draco::DT_INT32: return write_values<int32_t>(*a, n, out, out_len);
    case draco::DT_UINT32: return write_values<uint32_t>(*a, n, out, out_len);
    case draco::DT_FLOAT32: return write_values<float>(*a, n, out, out_len);
    default: return 2;
  }
}

}  // extern "C"
