package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.TreeMap;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.render.ColourMap;
import volvis.render.RenderMode;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** The legend drawn into saved images and over the view, and the PNG writer behind them. */
class ColourLegendTest {
    @TempDir
    Path tmp;

    private static final int W = 400;
    private static final int H = 300;

    /** 256 colours no antialiased text makes: red = the entry, green = 255 − red, blue 0x80. */
    private static int[] marked() {
        int[] c = new int[256];
        for (int e = 0; e < 256; e++) {
            c[e] = 0xFF000000 | (e << 16) | ((255 - e) << 8) | 0x80;
        }
        return c;
    }

    private static boolean isBar(int rgb) {
        int r = (rgb >> 16) & 0xFF;
        return (rgb & 0xFF) == 0x80 && ((rgb >> 8) & 0xFF) == 255 - r;
    }

    private static RenderResult flat(int rgb) {
        return flat(rgb, W, H);
    }

    private static RenderResult flat(int rgb, int w, int h) {
        int[] px = new int[w * h];
        Arrays.fill(px, rgb);
        return new RenderResult(px, w, h, false, 0, 1);
    }

    @Test
    void theBarRunsFromTheWindowsFootToItsHeadInTheLowerRightCorner() {
        ColourLegend legend = new ColourLegend(marked(), 0, 255, "value");
        BufferedImage img = ColourLegend.image(flat(0xFF000000), legend);
        // column -> (row -> red) of the bar's pixels
        TreeMap<Integer, TreeMap<Integer, Integer>> bar = new TreeMap<>();
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int rgb = img.getRGB(x, y);
                if (isBar(rgb)) {
                    bar.computeIfAbsent(x, k -> new TreeMap<>()).put(y, (rgb >> 16) & 0xFF);
                }
            }
        }
        // as wide as a 40th of the shorter side, as tall as a third of the height
        assertEquals(Math.max(6, H / 40), bar.size(), "bar columns");
        for (TreeMap<Integer, Integer> col : bar.values()) {
            assertEquals(H / 3, col.size(), "bar rows");
            assertEquals(255, col.firstEntry().getValue(), "the head is the window's top");
            assertEquals(0, col.lastEntry().getValue(), "the foot is its bottom");
            int prev = 256;
            for (int red : col.values()) {
                assertTrue(red <= prev, "the colours fall from head to foot");
                prev = red;
            }
            assertTrue(col.firstKey() > H / 2, "in the lower half");
        }
        assertTrue(bar.firstKey() > W / 2, "in the right half");
        assertTrue(bar.lastKey() < W - 3, "clear of the edge");
    }

    @Test
    void theBoxDarkensWhatIsUnderItAndCarriesText() {
        ColourLegend legend = new ColourLegend(marked(), -1.5, 2000, "density");
        BufferedImage onWhite = ColourLegend.image(flat(0xFFFFFFFF), legend);
        assertEquals(0xFFFFFF, onWhite.getRGB(0, 0) & 0xFFFFFF, "the rest of the image is untouched");
        assertEquals(0xFFFFFF, onWhite.getRGB(W - 1, H - 1) & 0xFFFFFF, "a margin is left at the corner");
        int barX = -1;
        int barY = -1;
        for (int y = 0; y < H && barX < 0; y++) {
            for (int x = 0; x < W; x++) {
                if (isBar(onWhite.getRGB(x, y))) {
                    barX = x;
                    barY = y;
                    break;
                }
            }
        }
        assertTrue(barX > 0, "a bar");
        int beside = onWhite.getRGB(barX - 2, barY + 5) & 0xFF;
        assertTrue(beside < 200, "the box behind the bar is dark: " + beside);
        // on black, the only bright pixels are the labels' text, above and below the bar
        BufferedImage onBlack = ColourLegend.image(flat(0xFF000000), legend);
        int above = 0;
        int below = 0;
        for (int y = 0; y < H; y++) {
            for (int x = W / 2; x < W; x++) {
                int rgb = onBlack.getRGB(x, y);
                if (!isBar(rgb) && (rgb & 0xFF) > 128 && ((rgb >> 8) & 0xFF) > 128 && ((rgb >> 16) & 0xFF) > 128) {
                    if (y < barY) {
                        above++;
                    } else {
                        below++;
                    }
                }
            }
        }
        assertTrue(above > 20, "the name and the top value above the bar: " + above);
        assertTrue(below > 5, "the bottom value below it: " + below);
    }

    /** The bounding box {x0, y0, x1, y1} (inclusive) of the pixels of {@code img} for which {@code test} holds, or null. */
    private static int[] bounds(BufferedImage img, java.util.function.IntPredicate test, int x0, int y0, int x1, int y1) {
        int[] b = null;
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                if (test.test(img.getRGB(x, y))) {
                    b = b == null ? new int[] {x, y, x, y} : new int[] {Math.min(b[0], x), Math.min(b[1], y), Math.max(b[2], x), Math.max(b[3], y)};
                }
            }
        }
        return b;
    }

    @Test
    void theBoxSitsAPadFromTheCornerWithItsLinesOfTextInsideIt() {
        // 400 x 300: a pad of 3 px, a font a 28th of the shorter side (10 px), a bar 7 x 100
        assertLayout(W, H, 3, 10, 7, 100);
        // 1600 x 1200: a pad of a hundredth (12), the font at its largest (16), a bar a 40th wide and a third high
        assertLayout(1600, 1200, 12, 16, 30, 400);
        // 256 x 256, the least side of the full legend: the least pad and font, a bar 6 x 85
        assertLayout(256, 256, 3, 9, 6, 85);
    }

    /**
     * Below 256 pixels the legend is compact: no title, the two values to the left of a bar a quarter of the image high
     * (at least 24 pixels and two lines), in a box a pad from the corner; in a 128² figure cell it covers under a tenth.
     */
    @Test
    void aSmallImagesLegendIsCompactTheValuesBesideTheBar() {
        java.awt.Font font = new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 9);
        java.awt.FontMetrics fm = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB).createGraphics().getFontMetrics(font);
        int[][] sizes = {{128, 128, 32}, {200, 180, 45}, {120, 70, 24}, {255, 300, 75}};
        for (int[] size : sizes) {
            int w = size[0];
            int h = size[1];
            int barH = size[2];
            String at = w + " x " + h + ": ";
            BufferedImage img = ColourLegend.image(flat(0xFFFFFFFF, w, h), new ColourLegend(marked(), -1.5, 2000, "density"));
            int[] box = bounds(img, rgb -> (rgb & 0xFFFFFF) != 0xFFFFFF, 0, 0, w - 1, h - 1);
            assertEquals(w - 1 - 3, box[2], at + "right edge a pad from the image's");
            assertEquals(h - 1 - 3, box[3], at + "bottom edge a pad from the image's");
            int textW = Math.max(fm.stringWidth("2000"), fm.stringWidth("-1.5"));
            assertEquals(textW + 6 + 3 * 3, box[2] - box[0] + 1, at + "the values, the bar and three pads wide");
            assertEquals(barH + 2 * 3, box[3] - box[1] + 1, at + "the bar and two pads high");
            int[] bar = bounds(img, ColourLegendTest::isBar, 0, 0, w - 1, h - 1);
            assertEquals(6, bar[2] - bar[0] + 1, at + "bar width");
            assertEquals(barH, bar[3] - bar[1] + 1, at + "bar height");
            assertEquals(box[2] - 3, bar[2], at + "the bar a pad from the box's right");
            assertEquals(box[1] + 3, bar[1], at + "and from its top");
            java.util.function.IntPredicate text = rgb -> !isBar(rgb) && (rgb & 0xFF) > 110;
            int[] ink = bounds(img, text, box[0], box[1], box[2], box[3]);
            assertTrue(ink[2] < bar[0], at + "all text left of the bar: no title across the box");
            int mid = (bar[1] + bar[3]) / 2;
            int[] top = bounds(img, text, box[0], box[1], bar[0] - 1, mid);
            int[] foot = bounds(img, text, box[0], mid + 1, bar[0] - 1, box[3]);
            assertTrue(top != null && foot != null, at + "a value at the bar's head and one at its foot");
            assertTrue(top[1] <= bar[1] + 2 && foot[3] >= bar[3] - 4, at + "level with the bar's ends");
            assertTrue(top[1] >= bar[1] - 1 && foot[3] <= bar[3] + 1, at + "and not beyond them");
            for (int[] t : new int[][] {top, foot}) {
                assertTrue(t[0] >= box[0] + 3 - 1 && t[0] <= box[0] + 3 + 2, at + "text starts a pad into the box: " + t[0] + " in " + box[0]);
            }
            if (w == 128) {
                int covered = (box[2] - box[0] + 1) * (box[3] - box[1] + 1);
                assertTrue(covered < w * h / 10, at + "covers " + covered + " of " + w * h + " pixels");
            }
        }
    }

    /**
     * The legend drawn into a white w x h image: its box a pad from the corner, three lines of text in a font of
     * {@code fontSize} beside a bar of barW x barH centred across the box, the text a pad into it.
     */
    private static void assertLayout(int w, int h, int pad, int fontSize, int barW, int barH) {
        java.awt.Font font = new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, fontSize);
        java.awt.FontMetrics fm = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB).createGraphics().getFontMetrics(font);
        int lineH = fm.getHeight();
        for (String name : new String[] {"density", null}) {
            String at = w + " x " + h + ", " + name + ": ";
            BufferedImage img = ColourLegend.image(flat(0xFFFFFFFF, w, h), new ColourLegend(marked(), -1.5, 2000, name));
            int[] box = bounds(img, rgb -> (rgb & 0xFFFFFF) != 0xFFFFFF, 0, 0, w - 1, h - 1);
            assertTrue(box != null, "a legend");
            assertEquals(w - 1 - pad, box[2], at + "right edge a pad from the image's");
            assertEquals(h - 1 - pad, box[3], at + "bottom edge a pad from the image's");
            int textW = Math.max(fm.stringWidth(name == null ? "" : name), Math.max(fm.stringWidth("2000"), fm.stringWidth("-1.5")));
            assertEquals(Math.max(barW, textW) + 2 * pad, box[2] - box[0] + 1, at + "as wide as the widest line and two pads");
            int[] bar = bounds(img, ColourLegendTest::isBar, 0, 0, w - 1, h - 1);
            assertEquals(barW, bar[2] - bar[0] + 1, at + "bar width");
            assertEquals(barH, bar[3] - bar[1] + 1, at + "bar height");
            assertEquals(bar[0] - box[0], box[2] - bar[2], 1, at + "the bar centred across the box");
            assertEquals(box[3] - box[1] + 1, barH + 3 * lineH + 2 * pad, at + "three lines of text and two pads besides the bar");
            assertEquals(box[1] + pad + 2 * lineH, bar[1], at + "two lines above the bar");
            // text: brighter than the box's grey (white over 160/255 black gives 95), antialiased at its edges
            java.util.function.IntPredicate text = rgb -> !isBar(rgb) && (rgb & 0xFF) > 110;
            int[] title = bounds(img, text, box[0], box[1], box[2], box[1] + pad + lineH - 1);
            int[] top = bounds(img, text, box[0], box[1] + pad + lineH, box[2], bar[1] - 1);
            int[] bottom = bounds(img, text, box[0], bar[3] + 1, box[2], box[3]);
            assertTrue(top != null && bottom != null, at + "the two values above and below the bar");
            assertTrue(name == null ? title == null : title != null, at + "a title line only with a name");
            for (int[] t : name == null ? new int[][] {top, bottom} : new int[][] {title, top, bottom}) {
                assertTrue(t[0] >= box[0] + pad - 1 && t[0] <= box[0] + pad + 2, at + "text starts a pad into the box: " + t[0] + " in " + box[0]);
                assertTrue(t[2] <= box[2] - pad + 1, at + "and ends a pad short of its right edge");
            }
            // each line's ink lies within its line: from the line's top to its descent below the baseline
            assertTrue(top[1] >= box[1] + pad + lineH && top[3] < box[1] + pad + 2 * lineH, at + "the top value on the second line");
            assertTrue(bottom[1] >= bar[3] + 1 && bottom[3] <= bar[3] + lineH, at + "the bottom value on the line below the bar");
            long grey = 0;
            for (int y = box[1]; y <= box[3]; y++) {
                for (int x = box[0]; x <= box[2]; x++) {
                    int v = img.getRGB(x, y) & 0xFF;
                    grey += !isBar(img.getRGB(x, y)) && v > 110 && v < 240 ? 1 : 0;
                }
            }
            assertTrue(grey > 10, at + "antialiased text has grey edges: " + grey);
        }
    }

    @Test
    void aLegendDrawnIntoAnAreaSitsInThatAreasCorner() {
        // the area 300 x 200 at (50, 40) of a 400 x 300 image: the legend is where it would be in a 300 x 200 image, moved by (50, 40)
        ColourLegend legend = new ColourLegend(marked(), 0, 255, "value");
        BufferedImage alone = ColourLegend.image(flat(0xFFFFFFFF, 300, 200), legend);
        BufferedImage big = ColourLegend.image(flat(0xFFFFFFFF, W, H), null);
        java.awt.Graphics2D g = big.createGraphics();
        legend.draw(g, 50, 40, 300, 200);
        g.dispose();
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                boolean inArea = x >= 50 && x < 350 && y >= 40 && y < 240;
                int expected = inArea ? alone.getRGB(x - 50, y - 40) : 0xFFFFFFFF;
                assertEquals(expected, big.getRGB(x, y), "at " + x + ", " + y);
            }
        }
    }

    @Test
    void withoutALegendTheImageIsTheFrame() {
        int[] px = new int[W * H];
        for (int i = 0; i < px.length; i++) {
            px[i] = 0xFF000000 | (i * 2654435761L > 0 ? (int) (i * 2654435761L) & 0xFFFFFF : i);
        }
        RenderResult r = new RenderResult(px, W, H, false, 0, 1);
        BufferedImage img = ColourLegend.image(r, null);
        int[] back = img.getRGB(0, 0, W, H, null, 0, W);
        assertArrayEquals(px, back);
    }

    @Test
    void numbersHaveFourSignificantDigitsWithoutTrailingZeros() {
        assertEquals("0", ColourLegend.number(0));
        assertEquals("255", ColourLegend.number(255));
        assertEquals("-3", ColourLegend.number(-3));
        assertEquals("9999999", ColourLegend.number(9_999_999));
        assertEquals("1.000e+07", ColourLegend.number(1e7));
        assertEquals("1.234e+08", ColourLegend.number(123_400_000.5));
        assertEquals("0.1", ColourLegend.number(0.1));
        assertEquals("12.35", ColourLegend.number(12.3456));
        assertEquals("-0.5", ColourLegend.number(-0.5));
        assertEquals("1.5", ColourLegend.number(1.5));
        // the two ends of a bar in one notation: both with an exponent where either needs one
        org.junit.jupiter.api.Assertions.assertArrayEquals(new String[] {"1e+06", "4.01e+08"}, ColourLegend.ends(1e6, 4.01e8));
        org.junit.jupiter.api.Assertions.assertArrayEquals(new String[] {"-2.5e+07", "0"}, ColourLegend.ends(-2.5e7, 0));
        org.junit.jupiter.api.Assertions.assertArrayEquals(new String[] {"0", "255"}, ColourLegend.ends(0, 255));
        org.junit.jupiter.api.Assertions.assertArrayEquals(new String[] {"1.234e+08", "1.235e+08"}, ColourLegend.ends(123_400_000.5, 123_500_000));
        assertEquals("100.5", ColourLegend.number(100.5));
        // an end next to nothing beside the range is 0 (the asteroid's v03: 4.6e-15 to 0.596); a tiny range keeps its ends
        org.junit.jupiter.api.Assertions.assertArrayEquals(new String[] {"0", "0.5963"}, ColourLegend.ends(4.618e-15, 0.5963));
        org.junit.jupiter.api.Assertions.assertArrayEquals(new String[] {"-0.5963", "0"}, ColourLegend.ends(-0.5963, -4.618e-15));
        org.junit.jupiter.api.Assertions.assertArrayEquals(new String[] {"1e-20", "3e-20"}, ColourLegend.ends(1e-20, 3e-20));
        org.junit.jupiter.api.Assertions.assertArrayEquals(new String[] {"6e-05", "5.963e-01"}, ColourLegend.ends(6e-5, 0.5963));
    }

    @Test
    void aLegendIsMadeOnlyForModesThatMapValuesToColoursWhenAskedFor() {
        float[] f = new float[27];
        for (int i = 0; i < f.length; i++) {
            f[i] = 10 + i;
        }
        Volume v = new Volume("pressure", DataType.FLOAT, new int[] {3, 3, 3}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, f);
        TransferFunction tf = volvis.tf.DefaultTransferFunctions.oneD(v.histogram());
        RenderSettings mip = RenderSettings.builder().mode(RenderMode.MIP).legend(true).colourMap(ColourMap.VIRIDIS).build();
        ColourLegend l = ColourLegend.of(v, tf, mip);
        assertNotNull(l);
        assertEquals("pressure", l.name());
        float[] w = ColourMap.window(v);
        assertEquals(w[0], l.lo());
        assertEquals(w[1], l.hi());
        assertEquals(256, l.colours().length);
        assertArrayEquals(ColourMap.VIRIDIS.legendColours(256, v, tf), l.colours());
        assertNull(ColourLegend.of(v, tf, mip.toBuilder().legend(false).build()), "not asked for");
        for (RenderMode m : List.of(RenderMode.COMPOSITE, RenderMode.TF2D, RenderMode.ISO)) {
            assertNull(ColourLegend.of(v, tf, mip.toBuilder().mode(m).build()), m + " has no colour map");
        }
        // the legend spans the frame's window: one given, and the slicer's own
        RenderSettings windowed = mip.toBuilder().window(new volvis.render.ColourWindow(12, 20)).build();
        ColourLegend g = ColourLegend.of(v, tf, windowed);
        assertEquals(12, g.lo());
        assertEquals(20, g.hi());
        assertArrayEquals(ColourMap.VIRIDIS.legendColours(256, new float[] {12, 20}, tf), g.colours());
        // the transfer function's colours are of the values: its legend spans the range, whatever the window
        ColourLegend tfLegend = ColourLegend.of(v, tf, windowed.toBuilder().colourMap(ColourMap.TRANSFER_FUNCTION).build());
        assertEquals(ColourMap.window(v)[0], tfLegend.lo());
        assertEquals(ColourMap.window(v)[1], tfLegend.hi());
        RenderSettings slicer = mip.toBuilder().mode(RenderMode.SLICER).build();
        float[] sw = ColourMap.window(v, slicer);
        assertEquals(sw[0], ColourLegend.of(v, tf, slicer).lo());
        assertEquals(sw[1], ColourLegend.of(v, tf, slicer).hi());
    }

    @Test
    void pngsHoldTheFramesPixelsAndAMissingFolderIsSaid() throws Exception {
        int[] px = new int[W * H];
        for (int i = 0; i < px.length; i++) {
            px[i] = 0xFF000000 | (i % 251) << 16 | (i % 241) << 8 | (i % 239);
        }
        RenderResult r = new RenderResult(px, W, H, false, 0, 1);
        Path out = tmp.resolve("frame.png");
        Png.write(r, out);
        BufferedImage back = ImageIO.read(out.toFile());
        assertEquals(W, back.getWidth());
        assertEquals(H, back.getHeight());
        assertArrayEquals(px, back.getRGB(0, 0, W, H, null, 0, W));
        Path nowhere = tmp.resolve("missing").resolve("frame.png");
        java.io.IOException e = assertThrows(java.io.IOException.class, () -> Png.write(r, nowhere));
        assertTrue(e.getMessage().startsWith(nowhere + ": folder "), e.getMessage());
        assertTrue(e.getMessage().endsWith("does not exist"), e.getMessage());
    }
    /**
     * A write that fails part way, as on a full disk: one line naming the file and the system's reason, the image that
     * had the name before left as it was, and no part of the new one beside it. Then a write that succeeds replaces it.
     */
    @Test
    void aPngWriteThatFailsPartWayLeavesTheOldImageAndNoPart() throws Exception {
        RenderResult first = new RenderResult(new int[] {0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFFFF}, 2, 2, false, 0, 1);
        Path out = tmp.resolve("kept.png");
        Png.write(first, out);
        byte[] before = java.nio.file.Files.readAllBytes(out);
        java.io.IOException e = assertThrows(java.io.IOException.class, () -> Png.write(Png.image(first), out, (img, stream) -> {
            stream.write(new byte[] {(byte) 0x89, 'P', 'N', 'G'});
            throw new java.io.IOException("No space left on device");
        }));
        assertEquals(out + ": cannot write: No space left on device", e.getMessage());
        assertArrayEquals(before, java.nio.file.Files.readAllBytes(out), "the old image is whole");
        try (java.util.stream.Stream<Path> files = java.nio.file.Files.list(tmp)) {
            assertEquals(java.util.List.of(out), files.toList(), "nothing else left in the folder");
        }
        RenderResult second = new RenderResult(new int[] {0xFF000000, 0xFF000000, 0xFF000000, 0xFF123456}, 2, 2, false, 0, 1);
        Png.write(second, out);
        assertEquals(0xFF123456, ImageIO.read(out.toFile()).getRGB(1, 1), "a write that succeeds replaces it");
        try (java.util.stream.Stream<Path> files = java.nio.file.Files.list(tmp)) {
            assertEquals(1, files.count(), "and leaves no part either");
        }
        // a pipe (a script's /dev/stdout) carries the image itself and is not replaced by a file of that name (a pipe in
        // the test's folder: a fault here must not replace a device of the machine's)
        Path fifo = tmp.resolve("pipe.png");
        Process mk;
        try {
            mk = new ProcessBuilder("mkfifo", fifo.toString()).start();
        } catch (java.io.IOException noMkfifo) {
            return;
        }
        if (mk.waitFor() != 0 || !java.nio.file.Files.exists(fifo)) {
            return;
        }
        java.util.concurrent.CompletableFuture<byte[]> read = java.util.concurrent.CompletableFuture.supplyAsync(() -> {
            try {
                return java.nio.file.Files.readAllBytes(fifo);
            } catch (java.io.IOException failed) {
                throw new java.io.UncheckedIOException(failed);
            }
        });
        Png.write(second, fifo);
        BufferedImage piped = ImageIO.read(new java.io.ByteArrayInputStream(read.get(20, java.util.concurrent.TimeUnit.SECONDS)));
        assertEquals(0xFF123456, piped.getRGB(1, 1), "the image through the pipe");
        assertFalse(java.nio.file.Files.isRegularFile(fifo), "the pipe is still a pipe");
    }
    /**
     * What a user's file keeps when an image replaces it: a link stays a link (its target gets the image), an older
     * image's permissions stay, a new image gets the permissions of a new file of the user's, and a long name still takes
     * its image (the file beside it is named after only its start).
     */
    @Test
    void anImageReplacingAFileKeepsItsLinkAndPermissionsAndALongNameIsTaken() throws Exception {
        RenderResult img = new RenderResult(new int[] {0xFF102030, 0xFF405060, 0xFF708090, 0xFFA0B0C0}, 2, 2, false, 0, 1);
        Path target = tmp.resolve("target.png");
        Png.write(img, target);
        Path link = java.nio.file.Files.createSymbolicLink(tmp.resolve("link.png"), target);
        RenderResult other = new RenderResult(new int[] {0xFF000000, 0xFF000000, 0xFF000000, 0xFF00FF00}, 2, 2, false, 0, 1);
        Png.write(other, link);
        assertTrue(java.nio.file.Files.isSymbolicLink(link), "the link is still a link");
        assertEquals(0xFF00FF00, ImageIO.read(target.toFile()).getRGB(1, 1), "its target has the image");
        boolean posix = java.nio.file.FileSystems.getDefault().supportedFileAttributeViews().contains("posix");
        if (posix) {
            java.util.Set<java.nio.file.attribute.PosixFilePermission> kept = java.nio.file.attribute.PosixFilePermissions.fromString("rw-r-----");
            java.nio.file.Files.setPosixFilePermissions(target, kept);
            Png.write(img, target);
            assertEquals(kept, java.nio.file.Files.getPosixFilePermissions(target), "an older image's permissions");
            Path fresh = tmp.resolve("fresh.png");
            Png.write(img, fresh);
            Path plain = java.nio.file.Files.createFile(tmp.resolve("plain.txt"));
            assertEquals(java.nio.file.Files.getPosixFilePermissions(plain), java.nio.file.Files.getPosixFilePermissions(fresh),
                    "a new image's are a new file's");
            java.nio.file.Files.delete(plain);
        }
        Path longName = tmp.resolve("a".repeat(240) + ".png");
        Png.write(img, longName);
        assertEquals(0xFFA0B0C0, ImageIO.read(longName.toFile()).getRGB(1, 1), "a long name");
        try (java.util.stream.Stream<Path> files = java.nio.file.Files.list(tmp)) {
            assertTrue(files.noneMatch(f -> f.getFileName().toString().endsWith(".part")), "no part left");
        }
    }
}
