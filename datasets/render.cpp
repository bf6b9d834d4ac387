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
  const std::vector<std::uint16_t>& casters;   // every caster
  const std::vector<std::uint16_t>& dcasters;  // dynamic casters
  const Primitive& dyn_bound;                  // their bounding sphere (br < 0: none)
};

bool lit_by(const SceneFrame& sc, const std::vector<std::uint16_t>& casters, const Vec3f& x) {
  const Vec3f d = sc.light - x;
  const float dd = dot(d, d);
  const float tmin = 2e-3f / std::sqrt(dd);
  for (std::uint16_t i : casters) {
    const Primitive& p = sc.prims[i];
    if (!may_hit(p, x, d, dd, 1.f)) continue;
    if (intersect(p, x, d, tmin, 1.f) > 0) return false;
  }
  return true;
}

inline Vec3f clamp255(Vec3f c) {
  return {std::min(c.x, 255.f), std::min(c.y, 255.f), std::min(c.z, 255.f)};
}

// Diffuse term (n . l, light shadows by `casters`) at x with normal n (facing the ray).
float diffuse_at(const SceneFrame& sc, const std::vector<std::uint16_t>& casters, const Vec3f& x,
                 const Vec3f& n) {
  const Vec3f l = sc.light - x;
  const float diffuse = dot(n, l) / norm(l);
  if (diffuse <= 0 || !lit_by(sc, casters, x)) return 0.f;
  return diffuse;
}

Vec3f shade_terms(const SceneFrame& sc, const Vec3f& albedo, float diffuse) {
  return clamp255(albedo * ((sc.ambient + sc.light_intensity * diffuse) * sc.gain * 255.f));
}

// Colour (0..255) of primitive `pi` hit by ray d at depth t, all casters.
Vec3f shade(const Ctx& c, int pi, const Vec3f& d, float t, float* cos_inc = nullptr) {
  const Primitive& p = c.sc.prims[pi];
  const Vec3f x = d * t;
  Vec3f n = normal_at(p, x);
  if (dot(n, d) > 0) n = -n;  // two-sided rectangles; rays leaving a box
  if (cos_inc) *cos_inc = -dot(n, d) / norm(d);
  return shade_terms(c.sc, albedo(c.sc.materials[p.material], p, x), diffuse_at(c.sc, c.casters, x, n));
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
  dtiles_.resize(tiles_.size());
  for (auto& t : dtiles_) t.clear();
  drows_.resize(tiles_y_);
  for (auto& r : drows_) r.clear();
  dcasters_.clear();
  const int first_dynamic = sc.static_key ? sc.static_count : 0;
  hair2d_.assign(sc.prims.size(), Hair2D{0, 0, 0, 0, -1});
  // Bounding sphere of the dynamic casters (one test before testing each of them).
  Vec3f lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  for (std::size_t i = first_dynamic; i < sc.prims.size(); ++i) {
    const Primitive& p = sc.prims[i];
    if (!p.casts_shadow || p.hair) continue;
    lo = {std::min(lo.x, p.bc.x - p.br), std::min(lo.y, p.bc.y - p.br), std::min(lo.z, p.bc.z - p.br)};
    hi = {std::max(hi.x, p.bc.x + p.br), std::max(hi.y, p.bc.y + p.br), std::max(hi.z, p.bc.z + p.br)};
  }
  dyn_bound_.bc = (lo + hi) * 0.5f;
  dyn_bound_.br = lo.x <= hi.x ? 0.5f * norm(hi - lo) * 1.001f : -1.f;
  const Intrinsics& K = s.K;
  for (std::size_t i = 0; i < sc.prims.size(); ++i) {
    const Primitive& p = sc.prims[i];
    const bool dynamic = int(i) >= first_dynamic;
    if (p.casts_shadow && !p.hair) {
      casters_.push_back(std::uint16_t(i));
      if (dynamic) dcasters_.push_back(std::uint16_t(i));
    }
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
    if (!p.hair && p.casts_shadow)
      for (int ty = ty0; ty <= ty1; ++ty) {
        rows_[ty].push_back(std::uint16_t(i));
        if (dynamic) drows_[ty].push_back(std::uint16_t(i));
      }
    const int tx0 = std::max(0, int(std::floor((u0 - 1) / kTile)));
    const int tx1 = std::min(tiles_x_ - 1, int(std::floor((u1 + 1) / kTile)));
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx) {
        tiles_[std::size_t(ty) * tiles_x_ + tx].push_back(std::uint16_t(i));
        if (dynamic) dtiles_[std::size_t(ty) * tiles_x_ + tx].push_back(std::uint16_t(i));
      }
  }
}

void Renderer::build_light_grid(const std::vector<Primitive>& prims, const Vec3f& L) {
  LightGrid& g = lgrid_;
  g.on = false;
  if (dyn_bound_.br < 0) return;
  const Vec3f cl = dyn_bound_.bc - L;
  const float dist = norm(cl);
  if (dist <= 1.05f * dyn_bound_.br) return;  // light among the casters: test them all
  g.w = cl * (1.f / dist);
  const Vec3f hint = std::fabs(g.w.x) < 0.9f ? Vec3f{1, 0, 0} : Vec3f{0, 1, 0};
  g.u = normalized(cross(hint, g.w));
  g.v = cross(g.w, g.u);
  g.cells.resize(LightGrid::kCells * LightGrid::kCells);
  for (auto& c : g.cells) c.clear();
  // Bounds of each caster in (a, b): x/z over [xc-r, xc+r] x [zc-r, zc+r] is extreme at corners.
  struct Box { float a0, a1, b0, b1; };
  std::vector<Box> boxes;
  float half = 0;
  for (std::uint16_t i : dcasters_) {
    const Primitive& p = prims[i];
    const Vec3f q = p.bc - L;
    const float xc = dot(q, g.u), yc = dot(q, g.v), zc = dot(q, g.w), r = p.br;
    if (zc - r <= 1e-3f) return;  // a caster reaches behind the light's plane: no grid
    auto range = [&](float c, float& lo, float& hi) {
      const float t[4] = {(c - r) / (zc - r), (c - r) / (zc + r), (c + r) / (zc - r), (c + r) / (zc + r)};
      lo = *std::min_element(t, t + 4);
      hi = *std::max_element(t, t + 4);
    };
    Box b;
    range(xc, b.a0, b.a1);
    range(yc, b.b0, b.b1);
    boxes.push_back(b);
    half = std::max({half, std::fabs(b.a0), std::fabs(b.a1), std::fabs(b.b0), std::fabs(b.b1)});
  }
  g.half = half * 1.001f;
  const int G = LightGrid::kCells;
  auto cell = [&](float a) { return clamp_value(int((a / g.half * 0.5f + 0.5f) * G), 0, G - 1); };
  for (std::size_t k = 0; k < boxes.size(); ++k)
    for (int cb = cell(boxes[k].b0); cb <= cell(boxes[k].b1); ++cb)
      for (int ca = cell(boxes[k].a0); ca <= cell(boxes[k].a1); ++ca)
        g.cells[std::size_t(cb) * G + ca].push_back(dcasters_[k]);
  g.on = true;
}

void Renderer::build_cache(const SceneFrame& sc, const RenderSettings& s) {
  const int W = s.width, H = s.height;
  const Intrinsics K = s.K;
  cache_.resize(std::size_t(W) * H);
  std::vector<std::uint16_t> static_casters;
  for (std::uint16_t i : casters_)
    if (i < sc.static_count) static_casters.push_back(i);
#pragma omp parallel for schedule(dynamic, 4)
  for (int y = 0; y < H; ++y) {
    const auto* trow = &tiles_[std::size_t(y / kTile) * tiles_x_];
    for (int x = 0; x < W; ++x) {
      StaticPixel& c = cache_[std::size_t(y) * W + x];
      const Vec3f d{(x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.f};
      float best = kFar;
      int bi = -1;
      for (std::uint16_t pi : trow[x / kTile]) {
        if (pi >= sc.static_count) continue;
        const float t = intersect(sc.prims[pi], Vec3f{0, 0, 0}, d, kNear, best);
        if (t > 0) best = t, bi = pi;
      }
      c = {0, 0, 0, {0, 0, 0}, std::int16_t(bi), 0};
      if (bi < 0) continue;
      const Primitive& p = sc.prims[bi];
      const Vec3f X = d * best;
      Vec3f n = normal_at(p, X);
      if (dot(n, d) > 0) n = -n;
      c.t = best;
      c.cos_inc = -dot(n, d) / norm(d);
      c.albedo = albedo(sc.materials[p.material], p, X);
      c.diffuse = diffuse_at(sc, static_casters, X, n);
      const Vec3f dp = Vec3f{-s.baseline, 0, 0} - X;
      const float dd = dot(dp, dp), tmin = 1e-3f / std::sqrt(dd);
      for (std::uint16_t pi : rows_[y / kTile]) {
        if (pi >= sc.static_count) continue;
        const Primitive& q = sc.prims[pi];
        if (may_hit(q, X, dp, dd, 1.f) && intersect(q, X, dp, tmin, 1.f) > 0) {
          c.projector_blocked = 1;
          break;
        }
      }
    }
  }
  cache_key_ = sc.static_key;
  cache_w_ = W;
  cache_h_ = H;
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
  const bool cached = sc.static_key != 0;
  if (cached && (cache_key_ != sc.static_key || cache_w_ != W || cache_h_ != H)) build_cache(sc, s);
  const int nstatic = cached ? sc.static_count : 0;
  const Intrinsics K = s.K;
  const Ctx ctx{sc, casters_, dcasters_, dyn_bound_};
  std::vector<std::int16_t>& hit = hit_;  // primitive index of the centre hit
  std::vector<std::uint8_t>& near_hair = near_hair_;
  std::vector<std::uint8_t>& fgmask = fg_;
  hit.resize(std::size_t(W) * H);
  near_hair.resize(hit.size());
  fgmask.resize(hit.size());
  // Light visibility of a static point through the dynamic casters only.
  build_light_grid(sc.prims, sc.light);
  auto dyn_lit = [&](const Vec3f& X) {
    if (dyn_bound_.br < 0) return true;
    const Vec3f d = sc.light - X;
    if (!may_hit(dyn_bound_, X, d, dot(d, d), 1.f)) return true;
    if (!lgrid_.on) return lit_by(sc, dcasters_, X);
    // Occluders lie on the segment, i.e. in the direction of X as seen from the light.
    const Vec3f D = X - sc.light;
    const float dz = dot(D, lgrid_.w);
    if (dz <= 0) return true;
    const float a = dot(D, lgrid_.u) / dz, b = dot(D, lgrid_.v) / dz;
    if (std::fabs(a) >= lgrid_.half || std::fabs(b) >= lgrid_.half) return true;
    const int G = LightGrid::kCells;
    const int ca = clamp_value(int((a / lgrid_.half * 0.5f + 0.5f) * G), 0, G - 1);
    const int cb = clamp_value(int((b / lgrid_.half * 0.5f + 0.5f) * G), 0, G - 1);
    return lit_by(sc, lgrid_.cells[std::size_t(cb) * G + ca], X);
  };
  auto shade_static = [&](const StaticPixel& c, const Vec3f& dc) {
    const float diffuse = c.diffuse > 0 && dyn_lit(dc * c.t) ? c.diffuse : 0.f;
    return shade_terms(sc, c.albedo, diffuse);
  };

  // Pass 1: centre rays (dynamic primitives against the cached static hit).
#pragma omp parallel for schedule(dynamic, 4)
  for (int y = 0; y < H; ++y) {
    const auto* trow = &(cached ? dtiles_ : tiles_)[std::size_t(y / kTile) * tiles_x_];
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      const Vec3f d{(x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.f};
      float best = kFar;
      int bi = -1;
      if (cached && cache_[i].prim >= 0) best = cache_[i].t, bi = cache_[i].prim;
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
    const auto& dcasters_row = drows_[y / kTile];
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      const bool fg = fgmask[i];
      const bool is_static = hit[i] >= 0 && hit[i] < nstatic;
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
        if (is_static) {
          I = shade_static(cache_[i], dc);
          cos_inc = cache_[i].cos_inc;
        } else if (hit[i] >= 0) {
          I = shade(ctx, hit[i], dc, out.depth(x, y), &cos_inc);
        }
        if (fg) {
          alpha = 1;
          F = I;
          if (s.background_layer) {
            if (cached) {
              if (cache_[i].prim >= 0) B = shade_static(cache_[i], dc);
            } else {
              float best = kFar;
              int bi = -1;
              for (std::uint16_t pi : list) {
                if (sc.prims[pi].foreground) continue;
                const float t = intersect(sc.prims[pi], Vec3f{0, 0, 0}, dc, kNear, best);
                if (t > 0) best = t, bi = pi;
              }
              if (bi >= 0) B = shade(ctx, bi, dc, best);
            }
          }
        } else {
          B = I;
        }
      } else {
        float tf[kSuper * kSuper], tb[kSuper * kSuper];
        int pf[kSuper * kSuper], pb[kSuper * kSuper];
        Vec3f ds[kSuper * kSuper];
        int covered = 0;
        // Candidates for this pixel: every solid primitive of the tile and the strands passing
        // within reach (subsamples are within 0.375 px of the centre; Hair2D::w has 0.75).
        thread_local std::vector<std::uint16_t> cand;
        cand.clear();
        for (std::uint16_t pi : list) {
          if (sc.prims[pi].hair) {
            const Hair2D& h = hair2d_[pi];
            if (h.w < 0 || seg_dist(float(x), float(y), h.ax, h.ay, h.bx, h.by) > h.w) continue;
          }
          cand.push_back(pi);
        }
        for (int k = 0; k < kSuper * kSuper; ++k) {
          const float sx = x + ((k % kSuper) + 0.5f) * sub - 0.5f;
          const float sy = y + ((k / kSuper) + 0.5f) * sub - 0.5f;
          ds[k] = {(sx - K.cx) / K.fx, (sy - K.cy) / K.fy, 1.f};
          tf[k] = tb[k] = kFar;
          pf[k] = pb[k] = -1;
          for (std::uint16_t pi : cand) {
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
        if (is_static) {
          cos_inc = cache_[i].cos_inc;
        } else if (hit[i] >= 0) {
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
        bool blocked = is_static && cache_[i].projector_blocked;
        const bool skip = is_static && (dyn_bound_.br < 0 || !may_hit(dyn_bound_, X, d, dd, 1.f));
        if (!blocked && !skip) {
          for (std::uint16_t pi : is_static ? dcasters_row : casters_row) {
            const Primitive& p = sc.prims[pi];
            if (!may_hit(p, X, d, dd, 1.f)) continue;
            if (intersect(p, X, d, tmin, 1.f) > 0) {
              blocked = true;
              break;
            }
          }
        }
        if (blocked) out.flags(x, y) |= kFlagProjectorShadow;
      }
    }
  }
}

}  // namespace t3d::synth
