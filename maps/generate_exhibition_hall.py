#!/usr/bin/env python3
"""Draws the suite's default building from the plans below.

maps/exhibition_hall.pgm, the ground floor: an exhibition hall of 40 m x 30 m (walls 0.2 m thick):
a 4 m east-west corridor across the middle, three exhibition rooms to the north joined by side
doors, two rooms and the entrance lobby to the south, exhibit stands in the rooms.
maps/exhibition_hall_upper.pgm, the upper floor: the same outer walls and corridor (a gallery),
four smaller rooms to the north, two to the south, and the void over the two-storey lobby
(unknown: no floor there) behind a railing. The stairs are the corridor's west end (x < 3 m),
free on both floors.
0.05 m cells, map_server conventions: 0 = occupied (black), 254 = free (white), 205 = unknown
(outside the building, the void). Map frame: x east, y north, metres, the building's south-west
corner at (0, 0); the images have a 1 m margin.

Run it again after changing a plan: python3 maps/generate_exhibition_hall.py
Then rebuild the two-floor OctoMap from both images (4 m storeys):
  ./pdr make-map --image maps/exhibition_hall.pgm --image maps/exhibition_hall_upper.pgm \
    --width-m 42 --origin -1,-1 --floor-height 4 --floor-height 4 \
    --out maps/exhibition_hall_2floors.bt
"""
import pathlib

RES = 0.05
MARGIN = 1.0
WIDTH_M, HEIGHT_M = 40.0, 30.0
WALL = 0.2

# Walls as rectangles (x0, y0, x1, y1) in metres.
walls = [
    (0, 0, WIDTH_M, WALL), (0, HEIGHT_M - WALL, WIDTH_M, HEIGHT_M),  # south, north
    (0, 0, WALL, HEIGHT_M), (WIDTH_M - WALL, 0, WIDTH_M, HEIGHT_M),  # west, east
    (0, 13.0 - WALL / 2, WIDTH_M, 13.0 + WALL / 2),                    # corridor, south side
    (0, 17.0 - WALL / 2, WIDTH_M, 17.0 + WALL / 2),                    # corridor, north side
    (13.0 - WALL / 2, 17.0, 13.0 + WALL / 2, HEIGHT_M),                # north rooms' partitions
    (27.0 - WALL / 2, 17.0, 27.0 + WALL / 2, HEIGHT_M),
    (18.0 - WALL / 2, 0, 18.0 + WALL / 2, 13.0),                       # lobby's side walls
    (22.0 - WALL / 2, 0, 22.0 + WALL / 2, 13.0),
]
# Openings cut through walls afterwards: (x0, y0, x1, y1).
doors = [
    (19.0, 0, 21.0, WALL),                          # entrance, south wall
    (18.5, 13.0 - WALL, 21.5, 13.0 + WALL),         # lobby opens onto the corridor
    (5.75, 17.0 - WALL, 7.25, 17.0 + WALL),         # north-west room
    (19.25, 17.0 - WALL, 20.75, 17.0 + WALL),       # north-middle room
    (32.75, 17.0 - WALL, 34.25, 17.0 + WALL),       # north-east room
    (13.0 - WALL, 24.0, 13.0 + WALL, 25.5),         # north-west <-> north-middle
    (27.0 - WALL, 24.0, 27.0 + WALL, 25.5),         # north-middle <-> north-east
    (8.25, 13.0 - WALL, 9.75, 13.0 + WALL),         # south-west room
    (30.25, 13.0 - WALL, 31.75, 13.0 + WALL),       # south-east room
]
# Exhibit stands (occupied blocks) inside the rooms.
stands = [
    (2.0, 19.0, 4.0, 22.0), (9.0, 19.0, 11.0, 22.0), (3.0, 27.0, 10.0, 28.0),  # north-west
    (15.5, 19.0, 17.5, 22.0), (22.5, 27.0, 25.0, 28.5),                        # north-middle
    (36.0, 20.0, 38.0, 28.0), (29.0, 27.5, 32.0, 28.5),                        # north-east
    (3.0, 3.0, 7.0, 5.0), (11.0, 7.0, 15.0, 9.0),                              # south-west
    (25.0, 3.0, 29.0, 5.0), (33.0, 7.0, 37.0, 9.0),                            # south-east
]


# The upper floor.
upper_walls = [
    (0, 0, WIDTH_M, WALL), (0, HEIGHT_M - WALL, WIDTH_M, HEIGHT_M),
    (0, 0, WALL, HEIGHT_M), (WIDTH_M - WALL, 0, WIDTH_M, HEIGHT_M),
    (0, 13.0 - WALL / 2, WIDTH_M, 13.0 + WALL / 2),
    (0, 17.0 - WALL / 2, WIDTH_M, 17.0 + WALL / 2),
    (10.0 - WALL / 2, 17.0, 10.0 + WALL / 2, HEIGHT_M),                # north rooms' partitions
    (20.0 - WALL / 2, 17.0, 20.0 + WALL / 2, HEIGHT_M),
    (30.0 - WALL / 2, 17.0, 30.0 + WALL / 2, HEIGHT_M),
    (18.0 - WALL / 2, 0, 18.0 + WALL / 2, 13.0),                       # railing around the void
    (22.0 - WALL / 2, 0, 22.0 + WALL / 2, 13.0),
]
upper_doors = [
    (4.25, 17.0 - WALL, 5.75, 17.0 + WALL), (14.25, 17.0 - WALL, 15.75, 17.0 + WALL),
    (24.25, 17.0 - WALL, 25.75, 17.0 + WALL), (34.25, 17.0 - WALL, 35.75, 17.0 + WALL),
    (8.25, 13.0 - WALL, 9.75, 13.0 + WALL), (30.25, 13.0 - WALL, 31.75, 13.0 + WALL),
]
upper_stands = [(2.0, 20.0, 3.0, 27.0), (36.5, 20.0, 37.5, 27.0), (5.0, 4.0, 12.0, 5.0),
                (28.0, 4.0, 35.0, 5.0)]
# No floor over the lobby: the void, inside the railing and the south wall.
upper_void = [(18.0 + WALL / 2, WALL, 22.0 - WALL / 2, 13.0 - WALL / 2)]


def draw(walls, doors, stands, voids):
    cols = int(round((WIDTH_M + 2 * MARGIN) / RES))
    rows = int(round((HEIGHT_M + 2 * MARGIN) / RES))
    grid = [[205] * cols for _ in range(rows)]

    def fill(rect, value):
        x0, y0, x1, y1 = rect
        c0 = int(round((x0 + MARGIN) / RES))
        c1 = int(round((x1 + MARGIN) / RES))
        r0 = int(round((y0 + MARGIN) / RES))
        r1 = int(round((y1 + MARGIN) / RES))
        for r in range(max(r0, 0), min(r1, rows)):
            row = grid[rows - 1 - r]  # image row 0 is the top (largest y)
            for c in range(max(c0, 0), min(c1, cols)):
                row[c] = value

    fill((0, 0, WIDTH_M, HEIGHT_M), 254)
    for w in walls:
        fill(w, 0)
    for d in doors:
        fill(d, 254)
    for s in stands:
        fill(s, 0)
    for v in voids:
        fill(v, 205)
    return cols, rows, grid


def write(name, title, plan):
    cols, rows, grid = draw(*plan)
    here = pathlib.Path(__file__).resolve().parent
    with open(here / (name + ".pgm"), "wb") as f:
        f.write(b"P5\n# %s: maps/generate_exhibition_hall.py\n%d %d\n255\n" % (name.encode(), cols, rows))
        f.write(bytes(v for row in grid for v in row))
    (here / (name + ".yaml")).write_text(
        f"# {title} (maps/generate_exhibition_hall.py): 40 m x 30 m.\n"
        f"image: {name}.pgm\n"
        f"resolution: {RES}\n"
        f"origin: [{-MARGIN}, {-MARGIN}, 0.0]\n"
        "negate: 0\n"
        "occupied_thresh: 0.65\n"
        "free_thresh: 0.196\n")


def main():
    write("exhibition_hall", "The suite's default building", (walls, doors, stands, []))
    write("exhibition_hall_upper", "The default building's upper floor",
          (upper_walls, upper_doors, upper_stands, upper_void))


if __name__ == "__main__":
    main()
