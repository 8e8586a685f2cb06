package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * What the window and the command line read from the render package's registries and small value
 * types: names, keys, lists for help texts, legends, crop and clip values, and the checks that refuse
 * a bad one.
 */
class RegistryAndValuesTest {
    @Test
    void modesHaveTheirKeysInRegistryOrderAndDistinctNames() {
        RenderMode[] all = RenderMode.values();
        Set<String> names = new HashSet<>();
        Set<String> shown = new HashSet<>();
        for (int i = 0; i < all.length; i++) {
            assertEquals(i + 1, all[i].key(), all[i] + "'s key is its place from 1");
            assertTrue(names.add(all[i].label()));
            assertTrue(all[i].displayName().length() > 2 && shown.add(all[i].displayName()), all[i] + " has a display name of its own");
            assertSame(all[i], RenderMode.fromLabel(" " + all[i].label().toUpperCase(java.util.Locale.ROOT) + " "));
        }
        List<String> labels = RenderMode.labels();
        assertEquals(all.length, labels.size());
        assertEquals(all[0].label(), labels.get(0));
        List<String> iterated = new ArrayList<>();
        new RenderMode.Labels().forEach(iterated::add);
        assertEquals(labels, iterated);
        // "a, b, ... or z"
        String list = RenderMode.labelList();
        assertEquals(String.join(", ", labels.subList(0, labels.size() - 1)) + " or " + labels.get(labels.size() - 1), list);
    }

    @Test
    void whichModesShadeAndWhichMapColours() {
        assertTrue(RenderMode.COMPOSITE.shades());
        assertTrue(RenderMode.TF2D.shades());
        assertFalse(RenderMode.MIP.shades());
        assertFalse(RenderMode.SLICER.shades());
        assertTrue(RenderMode.MIP.usesColourMap());
        assertFalse(RenderMode.COMPOSITE.usesColourMap());
        assertTrue(RenderMode.TF2D.needsGradient());
        assertFalse(RenderMode.MIP.needsGradient());
    }

    @Test
    void aModeDefinitionRefusesMissingPartsAndABadName() {
        ModeDefinition ok = RenderMode.MIP.definition();
        assertThrows(IllegalArgumentException.class, () -> new ModeDefinition("Bad Name", "x", ok.colouring(), ok.lighting(), ok.skipping(),
                ok.samples(), ok.factory()));
        assertThrows(IllegalArgumentException.class, () -> new ModeDefinition(null, "x", ok.colouring(), ok.lighting(), ok.skipping(),
                ok.samples(), ok.factory()));
        assertThrows(IllegalArgumentException.class, () -> new ModeDefinition("m", " ", ok.colouring(), ok.lighting(), ok.skipping(),
                ok.samples(), ok.factory()));
        assertThrows(IllegalArgumentException.class, () -> new ModeDefinition("m", null, ok.colouring(), ok.lighting(), ok.skipping(),
                ok.samples(), ok.factory()));
        assertThrows(IllegalArgumentException.class, () -> new ModeDefinition("m", "M", ModeDefinition.Colouring.COLOUR_MAP, ok.lighting(),
                ModeDefinition.Skipping.TRANSPARENT_BLOCKS, ok.samples(), ok.factory()));
        // the same parts with a good name are fine, and skipping transparent blocks needs a transfer function
        assertEquals("m-2", new ModeDefinition("m-2", "M", ok.colouring(), ok.lighting(), ok.skipping(), ok.samples(), ok.factory()).name());
        assertEquals("m", new ModeDefinition("m", "M", ModeDefinition.Colouring.TRANSFER_FUNCTION_1D, ok.lighting(),
                ModeDefinition.Skipping.TRANSPARENT_BLOCKS, ok.samples(), ok.factory()).name());
        assertEquals("m", new ModeDefinition("m", "M", ModeDefinition.Colouring.COLOUR_MAP, ok.lighting(),
                ModeDefinition.Skipping.VALUE_BOUNDS, ok.samples(), ok.factory()).name());
    }

    @Test
    void filtersAreFoundByTheirCommandLineNames() {
        Set<String> shown = new HashSet<>();
        for (Interpolation i : Interpolation.values()) {
            assertSame(i, Interpolation.byCliName(i.cliName()));
            assertTrue(i.cliName().length() > 3);
            assertTrue(shown.add(i.displayName()) && i.displayName().length() > 3);
        }
        assertNull(Interpolation.byCliName("cubic"));
        assertEquals("nearest, trilinear, cubic-bspline, catmull-rom", Interpolation.cliNames());
    }

    @Test
    void theCropBoxNamesItsAxesAndRefusesAnEmptyOrOutsideRange() {
        CropBox c = new CropBox(0.1, 0.2, 0.3, 0.4, 0.5, 0.6);
        assertArrayEquals(new double[] {0.1, 0.3, 0.5}, new double[] {c.lo(0), c.lo(1), c.lo(2)});
        assertArrayEquals(new double[] {0.2, 0.4, 0.6}, new double[] {c.hi(0), c.hi(1), c.hi(2)});
        assertFalse(c.isFull());
        assertTrue(new CropBox(0, 1, 0, 1, 0, 1).isFull());
        // the range may touch both ends but not be empty, on every axis
        assertTrue(new CropBox(0, 1e-9, 0, 1, 0, 1).lo(0) == 0);
        String[] axes = {"x", "y", "z"};
        for (int a = 0; a < 3; a++) {
            for (double[] bad : new double[][] {{0.5, 0.5}, {-1e-9, 1}, {0, 1 + 1e-9}, {0.6, 0.5}}) {
                double[] v = {0, 1, 0, 1, 0, 1};
                v[2 * a] = bad[0];
                v[2 * a + 1] = bad[1];
                IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new CropBox(v[0], v[1], v[2], v[3], v[4], v[5]));
                assertTrue(e.getMessage().startsWith("the crop box's " + axes[a] + " range"), e.getMessage());
            }
        }
    }

    @Test
    void theClipPlaneIsNormalisedAndKeepsItsPlaneWhenTurnedOnOrOff() {
        ClipPlane p = new ClipPlane(true, 0, 3, 4, 2);
        assertArrayEquals(new double[] {0, 0.6, 0.8}, new double[] {p.nx(), p.ny(), p.nz()}, 1e-15);
        ClipPlane off = p.withEnabled(false);
        assertFalse(off.enabled());
        assertEquals(p, off.withEnabled(true));
        assertThrows(IllegalArgumentException.class, () -> new ClipPlane(true, 0, 0, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new ClipPlane(true, 1, 0, 0, Double.NaN));
        // a tiny but non-zero normal is a direction
        assertEquals(1, new ClipPlane(true, 1e-100, 0, 0, 0).nx(), 1e-12);
    }

    @Test
    void anIsosurfaceMovesWithItsColourAndRefusesOpacitiesOutsideTheUnitRange() {
        Isosurface s = new Isosurface(5, 0.2, 0.4, 0.6, 0.5);
        assertEquals(new Isosurface(7, 0.2, 0.4, 0.6, 0.5), s.withValue(7));
        assertEquals(0, new Isosurface(1, 0, 0, 0, 0).opacity());
        assertEquals(1, new Isosurface(1, 1, 1, 1, 1).opacity());
        assertThrows(IllegalArgumentException.class, () -> new Isosurface(1, 1, 1, 1, 1 + 1e-9));
        assertThrows(IllegalArgumentException.class, () -> new Isosurface(1, 1, 1, 1, -1e-9));
    }

    @Test
    void aLegendRunsThroughItsMapOverTheVolumesRange() {
        Volume v = new Volume("r", DataType.FLOAT, new int[] {2, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, new float[] {10, 30});
        TransferFunction tf = TransferFunction.greyRamp(10, 30);
        for (ColourMap m : ColourMap.values()) {
            int[] c = m.legendColours(5, v, tf);
            assertEquals(5, c.length);
            if (m.tabulated()) {
                assertEquals(m.argb(0f), c[0], m + " starts at the map's bottom");
                assertEquals(m.argb(0.5f), c[2], m + " is the map's middle halfway");
                assertEquals(m.argb(1f), c[4], m + " ends at the map's top");
            } else {
                // the transfer function's own colours: its grey ramp from black to white
                assertEquals(0xFF000000, c[0]);
                assertEquals(0xFFFFFFFF, c[4]);
                int mid = Pixels.red(c[2]);
                assertTrue(mid > 120 && mid < 135, "the middle of the ramp: " + mid);
            }
            // one colour is the middle of the map
            assertEquals(m.tabulated() ? m.argb(0.5f) : m.legendColours(3, v, tf)[1], m.legendColours(1, v, tf)[0]);
        }
        List<String> names = new ArrayList<>();
        new ColourMap.Labels().forEach(names::add);
        assertEquals(ColourMap.values().length, names.size());
        for (ColourMap m : ColourMap.values()) {
            assertTrue(names.contains(m.label()));
            assertSame(m, ColourMap.fromLabel(m.label()));
            assertTrue(m.displayName().length() > 2);
        }
    }

    @Test
    void theColourWindowOfAConstantVolumePutsItsValueAtTheTop() {
        Volume c = new Volume("c", DataType.FLOAT, new int[] {2, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, new float[] {7, 7});
        assertArrayEquals(new float[] {6, 7}, ColourMap.window(c));
        Volume r = new Volume("r", DataType.FLOAT, new int[] {2, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, new float[] {-3, 7});
        assertArrayEquals(new float[] {-3, 7}, ColourMap.window(r));
    }
}
