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
        int lastX = (width - 1) / k * k;
        int lastY = (height - 1) / k * k;
        for (int y = 0; y < height; y++) {
            int ya = Math.min(y / k * k, lastY);
            int yb = Math.min(ya + k, lastY);
            float fy = yb > ya ? (y - ya) / (float) (yb - ya) : 0f;
            if (y > lastY) {
                fy = 0f;
            }
            for (int x = 0; x < width; x++) {
                if (x % k == 0 && y % k == 0) {
                    continue;
                }
                int xa = Math.min(x / k * k, lastX);
                int xb = Math.min(xa + k, lastX);
                float fx = xb > xa && x <= lastX ? (x - xa) / (float) (xb - xa) : 0f;
                int c00 = image[ya * width + xa];
                int c10 = image[ya * width + xb];
                int c01 = image[yb * width + xa];
                int c11 = image[yb * width + xb];
                image[y * width + x] = 0xFF000000
                        | (blend(c00 >> 16, c10 >> 16, c01 >> 16, c11 >> 16, fx, fy) << 16)
                        | (blend(c00 >> 8, c10 >> 8, c01 >> 8, c11 >> 8, fx, fy) << 8)
                        | blend(c00, c10, c01, c11, fx, fy);
            }
        }
    }

    private static int blend(int c00, int c10, int c01, int c11, float fx, float fy) {
        float top = (c00 & 0xFF) + fx * ((c10 & 0xFF) - (c00 & 0xFF));
        float bottom = (c01 & 0xFF) + fx * ((c11 & 0xFF) - (c01 & 0xFF));
        return (int) (top + fy * (bottom - top) + 0.5f);
    }
}
