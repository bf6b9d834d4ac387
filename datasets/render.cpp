#include "render.h"

#include <algorithm>
#include <cmath>

#include "rng.h"

namespace t3d::synth {
namespace {

constexpr float kNear = 0.02f;
constexpr float kFar = 1e4f;

inline float lattice(int x, int y, int z) {
  const std::uint64_t h = mix64((std::uint64_t(std::uint32_t(x)) << 42) ^
                                (std::uint64_t(std::uint32_t(y)) << 21) ^ std::uint32_t(z));
  return uniform01(h);
}
inline float smooth(float t) { return t * t * (3.f - 2.f * t); }

// Trilinear value noise in [0, 1].
float value_noise(Vec3f p) {
  const float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  const int x = int(fx), y = int(fy), z = int(fz);
  const float u = smooth(p.x - fx), v = smooth(p.y - fy), w = smooth(p.z - fz);
  float c[2][2];
  for (int j = 0; j < 2; ++j)
    for (int k = 0; k < 2; ++k)
      c[j][k] = lattice(x, y + j, z + k) * (1 - u) + lattice(x + 1, y + j, z + k) * u;
  const float a = c[0][0] * (1 - v) + c[1][0] * v, b = c[0][1] * (1 - v) + c[1][1] * v;
  return a * (1 - w) + b * w;
}

Vec3f albedo(const Material& m, const Primitive& p, const Vec3f& x) {
  if (m.texture == Texture::Uniform) return m.albedo;
  const Vec3f l = p.to_local(x) * (1.f / m.scale);
  float t = 0;
  switch (m.texture) {
    case Texture::Checker:
      t = float((int(std::floor(l.x)) + int(std::floor(l.y)) + int(std::floor(l.z))) & 1);
      break;
    case Texture::Noise:
      t = 0.65f * value_noise(l) + 0.35f * value_noise(l * 3.1f);
      break;
    case Texture::Stripes:
      t = 0.5f + 0.5f * std::sin(6.2831853f * l.y);
      break;
    default: break;
  }
  return m.albedo * (1 - t) + m.albedo2 * t;
}

struct Ctx {
  const SceneFrame& sc;
  const std::vector<std::uint16_t>& casters;
};

bool lit(const Ctx& c, const Vec3f& x) {
  const Vec3f d = c.sc.light - x;
  const float dd = dot(d, d);
  const float tmin = 2e-3f / std::sqrt(dd);
  for (std::uint16_t i : c.casters) {
    const Primitive& p = c.sc.prims[i];
    if (!may_hit(p, x, d, dd, 1.f)) continue;
    if (intersect(p, x, d, tmin, 1.f) > 0) return false;
  }
  return true;
}

// Colour (0..255) of primitive `pi` hit by ray d at depth t.
Vec3f shade(const Ctx& c, int pi, const Vec3f& d, float t, float* cos_inc = nullptr) {
  const Primitive& p = c.sc.prims[pi];
  const Vec3f x = d * t;
  Vec3f n = normal_at(p, x);
  if (dot(n, d) > 0) n = -n;  // two-sided rectangles; rays leaving a box
  if (cos_inc) *cos_inc = -dot(n, d) / norm(d);
  const Vec3f l = c.sc.light - x;
  const float ll = norm(l);
  float diffuse = dot(n, l) / ll;
  if (diffuse > 0 && !lit(c, x)) diffuse = 0;
  if (diffuse < 0) diffuse = 0;
  const float shading = (c.sc.ambient + c.sc.light_intensity * diffuse) * c.sc.gain * 255.f;
  return albedo(c.sc.materials[p.material], p, x) * shading;
}

// Distance from (px, py) to the segment a-b in the image, pixels.
inline float seg_dist(float px, float py, float ax, float ay, float bx, float by) {
  const float ux = bx - ax, uy = by - ay, wx = px - ax, wy = py - ay;
  const float uu = ux * ux + uy * uy;
  float s = uu > 0 ? (wx * ux + wy * uy) / uu : 0.f;
  s = s < 0 ? 0 : (s > 1 ? 1 : s);
  const float dx = wx - s * ux, dy = wy - s * uy;
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

void Renderer::build_tiles(const SceneFrame& sc, const RenderSettings& s) {
  tiles_x_ = (s.width + kTile - 1) / kTile;
  tiles_y_ = (s.height + kTile - 1) / kTile;
  tiles_.resize(std::size_t(tiles_x_) * tiles_y_);
  for (auto& t : tiles_) t.clear();
  rows_.resize(tiles_y_);
  for (auto& r : rows_) r.clear();
  casters_.clear();
  hair2d_.assign(sc.prims.size(), Hair2D{0, 0, 0, 0, -1});
  const Intrinsics& K = s.K;
  for (std::size_t i = 0; i < sc.prims.size(); ++i) {
    const Primitive& p = sc.prims[i];
    if (p.casts_shadow && !p.hair) casters_.push_back(std::uint16_t(i));
    if (p.bc.z + p.br <= kNear) continue;  // entirely behind the camera
    // Image bounding box of the bounding sphere: x/z over the box [X-R, X+R] x [Z-R, Z+R]
    // is extreme at its corners (z > 0), which bounds the sphere's projection.
    float u0 = -1e9f, u1 = 1e9f, v0 = -1e9f, v1 = 1e9f;
    const float zlo = p.bc.z - p.br, zhi = p.bc.z + p.br;
    if (zlo > kNear) {
      auto range = [&](float X, float f, float cc, float& lo, float& hi) {
        const float a[4] = {(X - p.br) / zlo, (X - p.br) / zhi, (X + p.br) / zlo, (X + p.br) / zhi};
        lo = f * *std::min_element(a, a + 4) + cc;
        hi = f * *std::max_element(a, a + 4) + cc;
      };
      range(p.bc.x, K.fx, K.cx, u0, u1);
      range(p.bc.y, K.fy, K.cy, v0, v1);
    }
    if (p.hair) {
      const Vec3f a = p.c, b = p.c + p.ax[1] * p.height;
      if (a.z > kNear && b.z > kNear) {
        const Vec2f pa = K.project(a), pb = K.project(b);
        hair2d_[i] = {pa.x, pa.y, pb.x, pb.y, p.radius * K.fx / std::min(a.z, b.z) + 0.75f};
      }
    }
    // Pixel centres are at integer coordinates; margin of one pixel for supersamples.
    const int ty0 = std::max(0, int(std::floor((v0 - 1) / kTile)));
    const int ty1 = std::min(tiles_y_ - 1, int(std::floor((v1 + 1) / kTile)));
    if (ty0 > ty1) continue;
    if (!p.hair)
      for (int ty = ty0; ty <= ty1; ++ty) rows_[ty].push_back(std::uint16_t(i));
    const int tx0 = std::max(0, int(std::floor((u0 - 1) / kTile)));
    const int tx1 = std::min(tiles_x_ - 1, int(std::floor((u1 + 1) / kTile)));
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx) tiles_[std::size_t(ty) * tiles_x_ + tx].push_back(std::uint16_t(i));
  }
}

void Renderer::render(const SceneFrame& sc, const RenderSettings& s, RenderLayers& out) {
  const int W = s.width, H = s.height;
  const Device cpu = Device::CPU;
  out.depth.resize(W, H, cpu);
  out.cos_incidence.resize(W, H, cpu);
  out.object_id.resize(W, H, cpu);
  out.flags.resize(W, H, cpu);
  out.supersampled.resize(W, H, cpu);
  out.alpha.resize(W, H, cpu);
  out.colour.resize(W, H, cpu);
  out.foreground.resize(W, H, cpu);
  out.background.resize(W, H, cpu);
  build_tiles(sc, s);
  const Intrinsics K = s.K;
  const Ctx ctx{sc, casters_};
  std::vector<std::int16_t>& hit = hit_;  // primitive index of the centre hit
  std::vector<std::uint8_t>& near_hair = near_hair_;
  std::vector<std::uint8_t>& fgmask = fg_;
  hit.resize(std::size_t(W) * H);
  near_hair.resize(hit.size());
  fgmask.resize(hit.size());

  // Pass 1: centre rays.
#pragma omp parallel for schedule(dynamic, 4)
  for (int y = 0; y < H; ++y) {
    const auto* trow = &tiles_[std::size_t(y / kTile) * tiles_x_];
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      const Vec3f d{(x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.f};
      float best = kFar;
      int bi = -1;
      bool hair_here = false;
      for (std::uint16_t pi : trow[x / kTile]) {
        const Primitive& p = sc.prims[pi];
        if (p.hair) {
          const Hair2D& h = hair2d_[pi];
          if (h.w < 0 || seg_dist(float(x), float(y), h.ax, h.ay, h.bx, h.by) > h.w) continue;
          hair_here = true;
        }
        const float t = intersect(p, Vec3f{0, 0, 0}, d, kNear, best);
        if (t > 0) {
          best = t;
          bi = pi;
        }
      }
      hit[i] = std::int16_t(bi);
      near_hair[i] = hair_here;
      fgmask[i] = bi >= 0 && sc.prims[bi].foreground;
      if (bi < 0) {
        out.depth(x, y) = 0;
        out.cos_incidence(x, y) = 0;
        out.object_id(x, y) = 0;
        out.flags(x, y) = 0;
        continue;
      }
      const Primitive& p = sc.prims[bi];
      out.depth(x, y) = best;  // d.z = 1, so t is z
      out.object_id(x, y) = p.id;
      out.flags(x, y) = std::uint8_t((p.foreground ? kFlagForeground : 0) |
                                     (sc.materials[p.material].no_depth ? kFlagNoDepth : 0));
    }
  }

  // Pass 2: colour, alpha (supersampled where coverage may be fractional), projector shadows.
  const float sub = 1.f / kSuper;
#pragma omp parallel for schedule(dynamic, 4)
  for (int y = 0; y < H; ++y) {
    const auto* trow = &tiles_[std::size_t(y / kTile) * tiles_x_];
    const auto& casters_row = rows_[y / kTile];
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      const bool fg = fgmask[i];
      bool ss = near_hair[i];
      for (int dy = -1; dy <= 1 && !ss; ++dy)
        for (int dx = -1; dx <= 1 && !ss; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= W || yy >= H) continue;
          ss = bool(fgmask[std::size_t(yy) * W + xx]) != fg;
        }
      out.supersampled(x, y) = ss;
      const Vec3f dc{(x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.f};
      Vec3f I{0, 0, 0}, F{0, 0, 0}, B{0, 0, 0};
      float alpha = 0, cos_inc = 0;
      const auto& list = trow[x / kTile];
      if (!ss) {
        if (hit[i] >= 0) I = shade(ctx, hit[i], dc, out.depth(x, y), &cos_inc);
        if (fg) {
          alpha = 1;
          F = I;
          if (s.background_layer) {
            float best = kFar;
            int bi = -1;
            for (std::uint16_t pi : list) {
              if (sc.prims[pi].foreground) continue;
              const float t = intersect(sc.prims[pi], Vec3f{0, 0, 0}, dc, kNear, best);
              if (t > 0) best = t, bi = pi;
            }
            if (bi >= 0) B = shade(ctx, bi, dc, best);
          }
        } else {
          B = I;
        }
      } else {
        float tf[kSuper * kSuper], tb[kSuper * kSuper];
        int pf[kSuper * kSuper], pb[kSuper * kSuper];
        Vec3f ds[kSuper * kSuper];
        int covered = 0;
        for (int k = 0; k < kSuper * kSuper; ++k) {
          const float sx = x + ((k % kSuper) + 0.5f) * sub - 0.5f;
          const float sy = y + ((k / kSuper) + 0.5f) * sub - 0.5f;
          ds[k] = {(sx - K.cx) / K.fx, (sy - K.cy) / K.fy, 1.f};
          tf[k] = tb[k] = kFar;
          pf[k] = pb[k] = -1;
          for (std::uint16_t pi : list) {
            const Primitive& p = sc.prims[pi];
            float& tt = p.foreground ? tf[k] : tb[k];
            const float t = intersect(p, Vec3f{0, 0, 0}, ds[k], kNear, tt);
            if (t > 0) {
              tt = t;
              (p.foreground ? pf[k] : pb[k]) = pi;
            }
          }
          if (pf[k] >= 0 && tf[k] < tb[k]) ++covered;
        }
        const int n = kSuper * kSuper;
        for (int k = 0; k < n; ++k) {
          const bool cov = pf[k] >= 0 && tf[k] < tb[k];
          if (cov) F = F + shade(ctx, pf[k], ds[k], tf[k]);
          else if (pb[k] >= 0) B = B + shade(ctx, pb[k], ds[k], tb[k]);
        }
        if (covered == n && (s.background_layer)) {
          for (int k = 0; k < n; ++k)
            if (pb[k] >= 0) B = B + shade(ctx, pb[k], ds[k], tb[k]);
        }
        alpha = float(covered) / n;
        if (covered > 0) F = F * (1.f / covered);
        if (covered < n) B = B * (1.f / (n - covered));
        else B = B * (1.f / n);
        // I = alpha F + (1 - alpha) B: the mean of the visible samples.
        I = F * alpha + B * (1.f - alpha);
        if (hit[i] >= 0) {
          const Primitive& p = sc.prims[hit[i]];
          Vec3f nn = normal_at(p, dc * out.depth(x, y));
          if (dot(nn, dc) > 0) nn = -nn;
          cos_inc = -dot(nn, dc) / norm(dc);
        }
      }
      out.colour(x, y) = I;
      out.foreground(x, y) = F;
      out.background(x, y) = B;
      out.alpha(x, y) = alpha;
      out.cos_incidence(x, y) = cos_inc;
      // Projector visibility: the segment from the point to the projector stays in this row's
      // epipolar plane, so only casters overlapping the row can block it.
      if (hit[i] >= 0) {
        const Vec3f X = dc * out.depth(x, y);
        const Vec3f d = Vec3f{-s.baseline, 0, 0} - X;
        const float dd = dot(d, d);
        const float tmin = 1e-3f / std::sqrt(dd);
        for (std::uint16_t pi : casters_row) {
          const Primitive& p = sc.prims[pi];
          if (!may_hit(p, X, d, dd, 1.f)) continue;
          if (intersect(p, X, d, tmin, 1.f) > 0) {
            out.flags(x, y) |= kFlagProjectorShadow;
            break;
          }
        }
      }
    }
  }
}

}  // namespace t3d::synth
