#include "neighbourList.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {

CellGrid makeGrid(const LeesEdwardsBox& box, double cutoff)
{
    CellGrid g;
    const double len[3] = {box.length.x, box.length.y, box.length.z};
    for (int d = 0; d < 3; ++d) {
        g.n[d] = std::max(1, static_cast<int>(std::floor(len[d] / cutoff)));
        g.size[d] = len[d] / g.n[d];
    }
    return g;
}

int cellIndex(const CellGrid& g, Vec3 r)
{
    const int ix = std::min(g.n[0] - 1, static_cast<int>(r.x / g.size[0]));
    const int iy = std::min(g.n[1] - 1, static_cast<int>(r.y / g.size[1]));
    const int iz = std::min(g.n[2] - 1, static_cast<int>(r.z / g.size[2]));
    return (iz * g.n[1] + iy) * g.n[0] + ix;
}

template <class T>
void permute(std::vector<T>& data, const std::vector<std::uint32_t>& order, std::vector<T>& scratch)
{
    scratch.resize(data.size());
    for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = data[order[k]];
    data.swap(scratch);
}

// Collects the non-zero springs of the old list in the new numbering, each as
// (a < b, u_ab), grouped by a in compressed rows.
void saveHistory(NeighbourList& list, std::size_t n)
{
    list.oldPairs.clear();
    if (list.valid) {
        for (std::size_t o = 0; o + 1 < list.start.size(); ++o) {
            for (std::uint32_t k = list.start[o]; k < list.start[o + 1]; ++k) {
                const Vec3 h = list.history[k];
                if (norm2(h) == 0.0) continue;
                const std::uint32_t a = list.newIndex[o];
                const std::uint32_t b = list.newIndex[list.partner[k]];
                // u_ij is antisymmetric in (i, j).
                if (a < b) list.oldPairs.push_back({a, b, h});
                else list.oldPairs.push_back({b, a, -h});
            }
        }
    }
    list.oldStart.assign(n + 1, 0);
    for (const auto& p : list.oldPairs) ++list.oldStart[p.a + 1];
    for (std::size_t i = 0; i < n; ++i) list.oldStart[i + 1] += list.oldStart[i];
    list.oldSorted.resize(list.oldPairs.size());
    std::vector<std::uint32_t>& fill = list.cellOf; // reuse as cursor
    fill.assign(list.oldStart.begin(), list.oldStart.end() - 1);
    for (const auto& p : list.oldPairs) list.oldSorted[fill[p.a]++] = p;
}

Vec3 oldHistory(const NeighbourList& list, std::uint32_t a, std::uint32_t b)
{
    for (std::uint32_t k = list.oldStart[a]; k < list.oldStart[a + 1]; ++k)
        if (list.oldSorted[k].b == b) return list.oldSorted[k].h;
    return Vec3{0, 0, 0};
}

void addPair(const NeighbourList& list, NeighbourList::Rows& rows, std::uint32_t i, std::uint32_t j,
             int code)
{
    rows.partner.push_back(j);
    rows.image.push_back(static_cast<std::uint8_t>(code));
    // Saved as (a < b, u_ab); u_ij is antisymmetric.
    const Vec3 h = i < j ? oldHistory(list, i, j) : -oldHistory(list, j, i);
    rows.history.push_back(h);
    rows.springSet.push_back(norm2(h) > 0.0 ? 1 : 0);
}

// Floor division for the image number of a wrapped cell index.
int imageOf(int raw, int n) { return raw >= 0 ? raw / n : -((n - 1 - raw) / n); }

// Neighbour cells of one cell with the image each is seen through.
struct Stencil {
    int count = 0;
    std::uint32_t cell[36];
    int code[36];
    int zImage[36];
    Vec3 shift[36];
};

Stencil stencilOf(const CellGrid& g, const LeesEdwardsBox& box, const ImageTable& images, int ix, int iy,
                  int iz)
{
    Stencil s;
    for (int dz = -1; dz <= 1; ++dz) {
        const int zImage = imageOf(iz + dz, g.n[2]);
        const int jz = iz + dz - zImage * g.n[2];
        // Across a z face the image row is shifted by the Lees-Edwards
        // offset, so four x cells are needed to cover the stencil.
        int xFirst = ix - 1, xCount = 3;
        if (zImage != 0) {
            // Image zImage of row jz sits at x + zImage * offset.
            xFirst = static_cast<int>(std::floor(ix - 1 - zImage * box.offset / g.size[0]));
            xCount = 4;
        }
        for (int dy = -1; dy <= 1; ++dy) {
            const int yImage = imageOf(iy + dy, g.n[1]);
            const int jy = iy + dy - yImage * g.n[1];
            for (int cx = 0; cx < xCount; ++cx) {
                // The cell tells the image: no minimum-image search needed.
                const int xImage = imageOf(xFirst + cx, g.n[0]);
                const int jx = xFirst + cx - xImage * g.n[0];
                s.cell[s.count] = static_cast<std::uint32_t>((jz * g.n[1] + jy) * g.n[0] + jx);
                s.code[s.count] = imageCode(xImage, yImage, zImage);
                s.zImage[s.count] = zImage;
                s.shift[s.count] = images.shift[s.code[s.count]];
                ++s.count;
            }
        }
    }
    return s;
}

void buildWithCells(const NeighbourList& list, NeighbourList::Rows& rows, const Particles& particles,
                    const LeesEdwardsBox& box, std::uint32_t begin, std::uint32_t end)
{
    const CellGrid& g = list.grid;
    const double cut2 = list.cutoff * list.cutoff;
    const ImageTable images = imageTable(box);
    // Particles are sorted by cell: the stencil is worked out once per cell.
    Stencil stencil;
    int lastCell = -1;
    for (std::uint32_t i = begin; i < end; ++i) {
        rows.start.push_back(static_cast<std::uint32_t>(rows.partner.size()));
        const Vec3 ri = particles.position[i];
        const int ix = std::min(g.n[0] - 1, static_cast<int>(ri.x / g.size[0]));
        const int iy = std::min(g.n[1] - 1, static_cast<int>(ri.y / g.size[1]));
        const int iz = std::min(g.n[2] - 1, static_cast<int>(ri.z / g.size[2]));
        const int own = (iz * g.n[1] + iy) * g.n[0] + ix;
        if (own != lastCell) {
            stencil = stencilOf(g, box, images, ix, iy, iz);
            lastCell = own;
        }
        for (int s = 0; s < stencil.count; ++s) {
            // A pair across the z face is listed in the row of its upper
            // particle (partner in the bottom layer, j < i), every other pair
            // in the row of its lower index: so every cell layer lists about
            // as many pairs, and a thread's slab reads particles of the next
            // slab up only, or of the bottom one (see partnerBands).
            if (stencil.zImage[s] < 0) continue;
            const std::uint32_t c = stencil.cell[s];
            const Vec3 shift = stencil.shift[s];
            const std::uint32_t first = stencil.zImage[s] > 0 ? list.cellStart[c] : std::max(list.cellStart[c], i + 1);
            // Two frozen particles (a chute's base) never move: their pair
            // is not listed (no particle is frozen in simple shear).
            const bool frozenI = particles.isFrozen(i);
            for (std::uint32_t j = first; j < list.cellStart[c + 1]; ++j)
                if (norm2(ri - particles.position[j] - shift) < cut2 && !(frozenI && particles.isFrozen(j)))
                    addPair(list, rows, i, j, stencil.code[s]);
        }
    }
}

void buildAllPairs(const NeighbourList& list, NeighbourList::Rows& rows, const Particles& particles,
                   const LeesEdwardsBox& box, std::uint32_t begin, std::uint32_t end)
{
    const double cut2 = list.cutoff * list.cutoff;
    const std::uint32_t n = static_cast<std::uint32_t>(particles.size());
    for (std::uint32_t i = begin; i < end; ++i) {
        rows.start.push_back(static_cast<std::uint32_t>(rows.partner.size()));
        const Vec3 ri = particles.position[i];
        for (std::uint32_t j = i + 1; j < n; ++j) {
            const Vec3 rj = particles.position[j];
            int iz;
            const Vec3 r = separation(box, ri, rj, iz);
            if (norm2(r) >= cut2 || (particles.isFrozen(i) && particles.isFrozen(j))) continue;
            // Recover the x and y image numbers of the minimum image found.
            const int ix = static_cast<int>(std::floor((ri.x - rj.x - iz * box.offset - r.x) / box.length.x + 0.5));
            const int iy = static_cast<int>(std::floor((ri.y - rj.y - r.y) / box.length.y + 0.5));
            addPair(list, rows, i, j, imageCode(ix, iy, iz));
        }
    }
}

} // namespace

void setSkin(NeighbourList& list, double diameter, double skin)
{
    list.skin = skin;
    list.cutoff = diameter + skin;
    list.valid = false;
}

void keepContactForces(NeighbourList& list)
{
    list.keepContactForces = true;
    list.contactForce.resize(list.partner.size());
}

void beginRebuild(Particles& particles, NeighbourList& list, LeesEdwardsBox& box, int parts)
{
    const std::size_t n = particles.size();
    box.wrapOffset();
    for (std::size_t i = 0; i < n; ++i) wrapIntoBox(box, particles.position[i], particles.velocity[i]);
    const CellGrid g = makeGrid(box, list.cutoff);
    list.grid = g;
    // Three cells across x and y are enough: the stencil's cells are then
    // distinct (across a z face, where four x cells are scanned, two may be
    // one cell seen through images a box length apart, of which at most one
    // is within the cutoff since L >= 3 cells >= 3 cutoffs). z keeps four
    // (the partner bands of threads reach two layers up).
    list.usedCells = g.n[0] >= 3 && g.n[1] >= 3 && g.n[2] >= 4;

    // Sort by cell with a stable counting sort (deterministic order).
    list.order.resize(n);
    if (list.usedCells) {
        const std::size_t nCells = static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2];
        list.cellStart.assign(nCells + 1, 0);
        std::vector<std::uint32_t>& cellOfParticle = list.idScratch;
        cellOfParticle.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            cellOfParticle[i] = static_cast<std::uint32_t>(cellIndex(g, particles.position[i]));
            ++list.cellStart[cellOfParticle[i] + 1];
        }
        for (std::size_t c = 0; c < nCells; ++c) list.cellStart[c + 1] += list.cellStart[c];
        list.cellOf.assign(list.cellStart.begin(), list.cellStart.end() - 1);
        for (std::size_t i = 0; i < n; ++i) list.order[list.cellOf[cellOfParticle[i]]++] = static_cast<std::uint32_t>(i);
    } else {
        for (std::size_t i = 0; i < n; ++i) list.order[i] = static_cast<std::uint32_t>(i);
    }
    list.newIndex.resize(n);
    for (std::size_t k = 0; k < n; ++k) list.newIndex[list.order[k]] = static_cast<std::uint32_t>(k);

    saveHistory(list, n);

    permute(particles.position, list.order, list.permuteScratch);
    permute(particles.velocity, list.order, list.permuteScratch);
    permute(particles.omega, list.order, list.permuteScratch);
    permute(particles.id, list.order, list.idScratch);

    list.rows.resize(std::max(1, parts));
    for (NeighbourList::Rows& r : list.rows) {
        r.start.clear();
        r.partner.clear();
        r.image.clear();
        r.history.clear();
        r.springSet.clear();
    }
}

void buildRows(const Particles& particles, NeighbourList& list, const LeesEdwardsBox& box, int part)
{
    const std::size_t n = particles.size();
    const std::size_t parts = list.rows.size();
    const auto begin = static_cast<std::uint32_t>(n * part / parts);
    const auto end = static_cast<std::uint32_t>(n * (part + 1) / parts);
    NeighbourList::Rows& rows = list.rows[part];
    if (list.usedCells) buildWithCells(list, rows, particles, box, begin, end);
    else buildAllPairs(list, rows, particles, box, begin, end);
}

namespace {

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from)
{
    to.insert(to.end(), from.begin(), from.end());
}

// Counts each particle's pairs (scratch: idScratch).
std::uint32_t mostPairsOfOneParticle(NeighbourList& list, std::size_t n)
{
    std::vector<std::uint32_t>& count = list.idScratch;
    count.assign(n, 0);
    for (std::uint32_t j : list.partner) ++count[j];
    std::uint32_t most = 0;
    for (std::size_t i = 0; i < n; ++i) most = std::max(most, count[i] + list.start[i + 1] - list.start[i]);
    return most;
}

void resetAfterBuild(Particles& particles, NeighbourList& list)
{
    list.maxPairs = mostPairsOfOneParticle(list, particles.size());
    if (list.keepContactForces) list.contactForce.resize(list.partner.size());
    list.affine = 0.0;
    std::fill(particles.displacement.begin(), particles.displacement.end(), Vec3{0, 0, 0});
    list.valid = true;
    ++list.builds;
}

} // namespace

void finishRebuild(Particles& particles, NeighbourList& list)
{
    if (list.rows.size() == 1) {
        // One part: take its arrays as they are (the swap keeps both
        // capacities, so rebuilding still does not allocate).
        NeighbourList::Rows& r = list.rows[0];
        list.start.swap(r.start);
        list.partner.swap(r.partner);
        list.image.swap(r.image);
        list.history.swap(r.history);
        list.springSet.swap(r.springSet);
        list.start.push_back(static_cast<std::uint32_t>(list.partner.size()));
        resetAfterBuild(particles, list);
        return;
    }
    list.start.clear();
    list.partner.clear();
    list.image.clear();
    list.history.clear();
    list.springSet.clear();
    for (const NeighbourList::Rows& r : list.rows) {
        const auto offset = static_cast<std::uint32_t>(list.partner.size());
        for (std::uint32_t s : r.start) list.start.push_back(s + offset);
        append(list.partner, r.partner);
        append(list.image, r.image);
        append(list.history, r.history);
        append(list.springSet, r.springSet);
    }
    list.start.push_back(static_cast<std::uint32_t>(list.partner.size()));
    resetAfterBuild(particles, list);
}

PartnerBands partnerBands(const NeighbourList& list, std::size_t count, std::uint32_t begin, std::uint32_t end)
{
    PartnerBands out;
    const auto n = static_cast<std::uint32_t>(count);
    if (begin >= end) return out;
    if (!list.usedCells || list.start.size() != count + 1) { // all pairs (j > i), or no list
        out.band[0] = {end, n};
        return out;
    }
    // Sorted by cell, z slowest: the particles of layer z start at cellStart[z * layer].
    const std::size_t layer = static_cast<std::size_t>(list.grid.n[0]) * list.grid.n[1];
    const auto nz = static_cast<std::size_t>(list.grid.n[2]);
    const auto layerStart = [&](std::size_t z) { return list.cellStart[std::min(z, nz) * layer]; };
    std::size_t last = 0; // layer of the range's last owner
    while (last + 1 < nz && layerStart(last + 1) <= end - 1) ++last;
    out.band[0] = {end, std::max(end, layerStart(last + 2))};
    if (last + 1 == nz) out.band[1] = {0, std::min(begin, layerStart(1))}; // across the z face
    return out;
}

void rebuildNeighbourList(Particles& particles, NeighbourList& list, LeesEdwardsBox& box)
{
    beginRebuild(particles, list, box, 1);
    buildRows(particles, list, box, 0);
    finishRebuild(particles, list);
}

} // namespace dem
