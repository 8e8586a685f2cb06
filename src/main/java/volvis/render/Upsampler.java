package volvis.render;

/**
 * Fills the pixels an interactive frame did not trace: those on the grid of every k-th pixel in x and
 * y hold traced colours, and each other pixel gets the bilinear blend of the four grid pixels around it
 * (or of the nearest ones at the right and bottom edges, past the last grid line).
 */
final class Upsampler {
    private Upsampler() {
    }

    static void fill(int[] image, int width, int height, int k) {
        fillRows(image, width, height, k, 0, height);
    }

    /**
     * {@link #fill} for rows [y0, y1) only. Each row reads only grid rows, which no row writes (their
     * grid pixels are traced, the rest are not read), so bands of rows may be filled at once on several threads.
     */
    static void fillRows(int[] image, int width, int height, int k, int y0, int y1) {
        int lastX = (width - 1) / k * k;
        int lastY = (height - 1) / k * k;
        // a cell's blend weights along x, the same expression per pixel as per cell: every cell left of the last grid
        // column spans k pixels (lastX is a multiple of k), the last one none (fx = 0). Read only where there is such a
        // cell, and then k <= lastX < width: the table is never longer than a row, whatever k is asked
        float[] fxs = new float[lastX > 0 ? k : 0];
        for (int d = 0; d < fxs.length; d++) {
            fxs[d] = d / (float) k;
        }
        for (int y = y0; y < y1; y++) {
            int ya = Math.min(y / k * k, lastY);
            int yb = Math.min(ya + k, lastY);
            float fy = yb > ya ? (y - ya) / (float) (yb - ya) : 0f;
            if (y > lastY) {
                fy = 0f;
            }
            boolean gridRow = y % k == 0;
            int row = y * width;
            int rowA = ya * width;
            int rowB = yb * width;
            // one grid cell [xa, xa + k) at a time; past the last grid column the nearest one, fx = 0
            for (int xa = 0; xa <= lastX; xa += k) {
                boolean last = xa == lastX;
                int xb = last ? xa : xa + k;
                int end = last ? width : xa + k;
                int c00 = image[rowA + xa];
                int c10 = image[rowA + xb];
                int c01 = image[rowB + xa];
                int c11 = image[rowB + xb];
                int from = gridRow ? xa + 1 : xa;
                if (c00 == c10 && c00 == c01 && c00 == c11) {
                    // four equal corners (the background, most of all): every blend is their colour, exactly
                    java.util.Arrays.fill(image, row + from, row + end, 0xFF000000 | c00);
                    continue;
                }
                for (int x = from; x < end; x++) {
                    float fx = last ? 0f : fxs[x - xa];
                    image[row + x] = 0xFF000000
                            | (blend(c00 >> 16, c10 >> 16, c01 >> 16, c11 >> 16, fx, fy) << 16)
                            | (blend(c00 >> 8, c10 >> 8, c01 >> 8, c11 >> 8, fx, fy) << 8)
                            | blend(c00, c10, c01, c11, fx, fy);
                }
            }
        }
    }

    private static int blend(int c00, int c10, int c01, int c11, float fx, float fy) {
        float top = (c00 & 0xFF) + fx * ((c10 & 0xFF) - (c00 & 0xFF));
        float bottom = (c01 & 0xFF) + fx * ((c11 & 0xFF) - (c01 & 0xFF));
        return (int) (top + fy * (bottom - top) + 0.5f);
    }
}
