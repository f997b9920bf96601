/*
 * image.c -- a road copied into one block of the caller's memory (mfmc_road_image_*): the
 * form in which a host that keeps all state in its own arrays holds a road (the STI keeps
 * it in WRKARR, src/sti/README.md).
 *
 * Layout (byte offsets from the block's start, which must be 8-byte aligned):
 *   0   the header: mark, version, image size, offset of the road and of its grid block
 *   64  struct mfmc_road, its grid pointers pointing into the block below
 *   ..  the grid block (an OpenCRG road's arrays), at a multiple of 16
 * The road remembers where it was last attached (image_at); when the block has been
 * copied elsewhere, attach moves every grid pointer by the distance moved.
 */
#include <stdint.h>
#include <string.h>

#include "road_internal.h"

#define IMAGE_MARK 0x4d464d43524f4144ull /* "MFMCROAD" */
#define IMAGE_VERSION 2u /* 2: the grid has seg_box */
#define IMAGE_HEAD 64u

typedef struct image_head {
    uint64_t mark, version, size, road_off, block_off, block_size;
} image_head;
_Static_assert(sizeof(image_head) <= IMAGE_HEAD, "the image header fits");

static size_t round16(size_t n) { return (n + 15u) & ~(size_t)15u; }

static size_t block_offset(void) { return round16(IMAGE_HEAD + sizeof(struct mfmc_road)); }

size_t mfmc_road_image_size(const mfmc_road *road)
{
    if (!road)
        return 0;
    return block_offset() + (road->block ? round16(road->block_size) : 0);
}

/* Move one pointer of the grid from the block at old to the block at new_block (integer
 * arithmetic: the old block may no longer exist). */
static void *moved(const void *p, uintptr_t old, char *new_block)
{
    if (!p)
        return NULL;
    return new_block + ((uintptr_t)p - old);
}

/* Re-point every grid array of r from the block at old to the block at nb. */
static void repoint(mfmc_road *r, uintptr_t old, char *nb)
{
    mfmc_road_grid *g = &r->g;
    g->u = moved(g->u, old, nb);
    g->v = moved(g->v, old, nb);
    g->z = moved(g->z, old, nb);
    g->refz = moved(g->refz, old, nb);
    g->bank = moved(g->bank, old, nb);
    g->px = moved(g->px, old, nb);
    g->py = moved(g->py, old, nb);
    g->tile = moved(g->tile, old, nb);
    g->cphi = moved(g->cphi, old, nb);
    g->sphi = moved(g->sphi, old, nb);
    g->seg_box = moved(g->seg_box, old, nb);
    r->block = nb;
}

mfmc_road *mfmc_road_image_write(const mfmc_road *road, void *mem, size_t size)
{
    image_head h;
    mfmc_road *r;
    char *base = mem;
    if (!road || !mem || ((uintptr_t)mem % 8u) != 0 || size < mfmc_road_image_size(road))
        return NULL;
    memset(&h, 0, sizeof h);
    h.mark = IMAGE_MARK;
    h.version = IMAGE_VERSION;
    h.size = mfmc_road_image_size(road);
    h.road_off = IMAGE_HEAD;
    h.block_off = road->block ? block_offset() : 0;
    h.block_size = road->block ? road->block_size : 0;
    memset(base, 0, IMAGE_HEAD);
    memcpy(base, &h, sizeof h);
    r = (mfmc_road *)(void *)(base + IMAGE_HEAD);
    memcpy(r, road, sizeof *r);
    memset(&r->alloc, 0, sizeof r->alloc); /* never freed through an allocator */
    if (road->block) {
        memcpy(base + h.block_off, road->block, road->block_size);
        repoint(r, (uintptr_t)road->block, base + h.block_off);
    }
    r->image_at = mem;
    return r;
}

mfmc_road *mfmc_road_image_attach(void *mem, size_t size)
{
    image_head h;
    mfmc_road *r;
    char *base = mem;
    if (!mem || ((uintptr_t)mem % 8u) != 0 || size < IMAGE_HEAD)
        return NULL;
    memcpy(&h, base, sizeof h);
    if (h.mark != IMAGE_MARK || h.version != IMAGE_VERSION || h.size > size ||
        h.road_off != IMAGE_HEAD || h.size < block_offset() ||
        (h.block_off && (h.block_off != block_offset() || h.block_size > h.size - h.block_off)))
        return NULL;
    r = (mfmc_road *)(void *)(base + IMAGE_HEAD);
    if (r->image_at != mem) {
        /* copied whole to another place: the block lies at the same offset there; the
         * old addresses only give the offsets of the arrays within it */
        if (h.block_off) {
            repoint(r, (uintptr_t)r->image_at + (uintptr_t)h.block_off, base + h.block_off);
        }
        r->image_at = mem;
    }
    return r;
}
