package volvis.tf;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * CT recognition and the CT presets' levels and knots on volumes whose histograms are chosen voxel by
 * voxel: levels are read in 512 bins over [min, max], so a range of 0 to 2048 gives bins 4 units wide.
 */
class CtPresetsTest {
    /** A volume of {@code type} holding {@code count[i]} voxels of {@code value[i]}, in a row. */
    private static Volume of(DataType type, double[] value, int[] count) {
        int n = Arrays.stream(count).sum();
        float[] v = new float[n];
        int p = 0;
        for (int i = 0; i < value.length; i++) {
            for (int c = 0; c < count[i]; c++) {
                v[p++] = (float) value[i];
            }
        }
        return new Volume("ct", type, new int[] {n, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    /**
     * Air at 0 and 6 (bins 0 and 1, both over twice their share of 4005 voxels), 5 voxels at 10 (bin 2, under
     * it), soft tissue's 1000 at 1002 (bin 250), 400 at 802, then 790 at 1402 (bin 350: the 99.5th percentile
     * of the 2205 above the air), 9 at 1802 and the maximum 2048.
     */
    private static Volume ct() {
        return of(DataType.SHORT, new double[] {0, 6, 10, 802, 1002, 1402, 1802, 2048},
                new int[] {1500, 300, 5, 400, 1000, 790, 9, 1});
    }

    @Test
    void ctIsIntegersOverAThousandUnitsWithAirBelowATenthOfTheVoxels() {
        assertTrue(CtPresets.looksLikeCt(ct()));
        for (DataType t : new DataType[] {DataType.SHORT, DataType.USHORT, DataType.INT, DataType.UINT}) {
            assertTrue(CtPresets.looksLikeCt(of(t, new double[] {0, 500, 1000}, new int[] {3, 10, 7})), t.toString());
        }
        for (DataType t : new DataType[] {DataType.BYTE, DataType.LONG}) {
            assertFalse(CtPresets.looksLikeCt(of(t, new double[] {0, 500, 1000}, new int[] {3, 10, 7})), t.toString());
        }
        // floats holding whole numbers (a NIfTI's scl_slope 1 and scl_inter -1024 make its int16 CT float), NaN and
        // infinite voxels aside; one voxel that is not whole in floats is a measurement, not CT
        for (DataType t : new DataType[] {DataType.FLOAT, DataType.DOUBLE}) {
            assertTrue(CtPresets.looksLikeCt(of(t, new double[] {-1024, 40, 1000}, new int[] {3, 10, 7})), t.toString());
            assertTrue(CtPresets.looksLikeCt(of(t, new double[] {-1024, Double.NaN, 40, 1000}, new int[] {3, 2, 10, 7})), t.toString());
            assertFalse(CtPresets.looksLikeCt(of(t, new double[] {-1024, 40, 40.5, 1000}, new int[] {3, 9, 1, 7})), t.toString());
        }
        assertFalse(CtPresets.looksLikeCt(of(DataType.FLOAT, new double[] {Double.NaN}, new int[] {4})), "nothing finite");
        // every float from 2^24 up is whole: a simulation's pressures in pascals are not CT, nor is one value past 16 bits
        assertFalse(CtPresets.looksLikeCt(of(DataType.FLOAT, new double[] {1e6, 2e8, 4e8}, new int[] {3, 10, 7})));
        assertFalse(CtPresets.looksLikeCt(of(DataType.FLOAT, new double[] {-1024, 40, 65537}, new int[] {3, 10, 7})));
        assertTrue(CtPresets.looksLikeCt(of(DataType.FLOAT, new double[] {-1024, 40, 65536}, new int[] {3, 10, 7})));
        // and so for 32-bit integers: the same data as uint32 and as float look alike
        for (DataType t : new DataType[] {DataType.INT, DataType.UINT, DataType.FLOAT}) {
            assertFalse(CtPresets.looksLikeCt(of(t, new double[] {0, 2e6, 4e9}, new int[] {3, 10, 7})), t.toString());
            assertTrue(CtPresets.looksLikeCt(of(t, new double[] {0, 40, 65536}, new int[] {3, 10, 7})), t.toString());
        }
        assertFalse(CtPresets.looksLikeCt(of(DataType.INT, new double[] {-65537, 40, 1000}, new int[] {3, 10, 7})));
        assertTrue(CtPresets.looksLikeCt(of(DataType.INT, new double[] {-65536, 40, 1000}, new int[] {3, 10, 7})));
        // in Hounsfield units: air at -1024
        assertTrue(CtPresets.looksLikeCt(of(DataType.SHORT, new double[] {-1024, 40, 1000}, new int[] {3, 10, 7})));
        // a range of exactly 1000 units is enough, 999 is not
        assertFalse(CtPresets.looksLikeCt(of(DataType.SHORT, new double[] {0, 500, 999}, new int[] {3, 10, 7})));
        // air is more than a tenth of the voxels in the lowest hundredth of the range: 2 of 20 is not
        assertFalse(CtPresets.looksLikeCt(of(DataType.SHORT, new double[] {0, 500, 1000}, new int[] {2, 10, 8})));
        // the lowest hundredth of [0, 1000]: 9 is in it, 10 is not
        assertTrue(CtPresets.looksLikeCt(of(DataType.SHORT, new double[] {0, 9, 500, 1000}, new int[] {2, 1, 10, 7})));
        assertFalse(CtPresets.looksLikeCt(of(DataType.SHORT, new double[] {0, 10, 500, 1000}, new int[] {2, 1, 10, 7})));
    }

    @Test
    void paddingIsAMinimumBelowMinus1500FollowedByMoreThanATwentiethOfTheBinsEmpty() {
        // 512 bins 10 units wide over [-3000, 2120]: the data after the padding start in bin 26 (above a twentieth,
        // 25.6 bins) or in bin 25 (not)
        Volume gap26 = of(DataType.SHORT, new double[] {-3000, -2735, 2120}, new int[] {50, 40, 10});
        assertEquals(-2740, CtPresets.paddingTop(gap26, volvis.volume.Histogram.of(gap26, 512)), 1e-9);
        Volume gap25 = of(DataType.SHORT, new double[] {-3000, -2745, 2120}, new int[] {50, 40, 10});
        assertTrue(Double.isNaN(CtPresets.paddingTop(gap25, volvis.volume.Histogram.of(gap25, 512))));
        // a minimum of -1500 is air, not padding; -1501 is padding
        Volume at1500 = of(DataType.SHORT, new double[] {-1500, -500, 3620}, new int[] {50, 40, 10});
        assertTrue(Double.isNaN(CtPresets.paddingTop(at1500, volvis.volume.Histogram.of(at1500, 512))));
        Volume below = of(DataType.SHORT, new double[] {-1501, -500, 3619}, new int[] {50, 40, 10});
        assertTrue(!Double.isNaN(CtPresets.paddingTop(below, volvis.volume.Histogram.of(below, 512))));
    }

    @Test
    void theLevelsAreTheModeAboveTheAirAndThe995thPercentileAboveIt() {
        assertArrayEquals(new double[] {1002, 1402}, CtPresets.levels(ct()), 1e-9);
        // of two equal bins above the air the lower is soft tissue
        Volume tie = of(DataType.SHORT, new double[] {0, 602, 1002, 1402, 2048}, new int[] {1500, 1000, 1000, 790, 1});
        assertEquals(602, CtPresets.levels(tie)[0], 1e-9);
    }

    @Test
    void aScannersPaddingFarBelowAirIsLeftOutOfTheLevels() throws java.io.IOException {
        // the shared stent CT moved to signed values (its 0 to 2000 less 1024), and the same with the air outside a
        // circular field of view set to -3024, as many scanners write it: the padding is not taken for the air
        java.nio.file.Path file = volvis.TestData.dataset("fld/stent-ct.fld");
        Volume stent = volvis.io.AvsReader.read(file, volvis.io.LoadProgress.NONE);
        int[] d = stent.dims();
        float[] hu = stent.values().clone();
        float[] padded = new float[hu.length];
        int outside = 0;
        for (int k = 0; k < d[2]; k++) {
            for (int j = 0; j < d[1]; j++) {
                for (int i = 0; i < d[0]; i++) {
                    int at = stent.index(i, j, k);
                    hu[at] -= 1024;
                    double x = i - (d[0] - 1) / 2.0;
                    double y = j - (d[1] - 1) / 2.0;
                    boolean out = x * x + y * y > 0.45 * 0.45 * d[0] * d[0] && hu[at] < stent.min() - 1024 + 20;
                    padded[at] = out ? -3024 : hu[at];
                    outside += out ? 1 : 0;
                }
            }
        }
        assertTrue(outside > 0.1 * hu.length, "the padding is more than a tenth of the voxels: " + outside);
        Volume plain = new Volume("hu", DataType.SHORT, d, stent.spacing(), stent.origin(), hu);
        Volume withPadding = new Volume("padded", DataType.SHORT, d, stent.spacing(), stent.origin(), padded);
        assertTrue(CtPresets.looksLikeCt(withPadding));
        // the same Hounsfield units as floats, as a scaled NIfTI gives them: CT, with the same levels
        Volume floats = new Volume("floats", DataType.FLOAT, d, stent.spacing(), stent.origin(), hu.clone());
        assertTrue(CtPresets.looksLikeCt(floats));
        assertArrayEquals(CtPresets.levels(plain), CtPresets.levels(floats), 0);
        double[] want = CtPresets.levels(plain);
        double[] got = CtPresets.levels(withPadding);
        double bin = (plain.max() - plain.min()) / 512;
        assertEquals(want[0], got[0], 2 * bin, "soft tissue");
        assertEquals(want[1], got[1], 2 * bin, "dense");
        // padding at 0 below HU + 1024 data is not padding (a minimum above -1500): the levels are read as before
        assertTrue(Double.isNaN(CtPresets.paddingTop(stent, volvis.volume.Histogram.of(stent, 512))));
    }

    @Test
    void paddingIsAMinimumBelowMinus1500FollowedByAnEmptyTwentiethOfTheBins() {
        // 512 bins over [min, 2048]: a minimum of -3072 gives bins of 10 units; data from -1000 begins at bin 207
        Volume padded = of(DataType.SHORT, new double[] {-3072, -1000, 40, 1000, 2048}, new int[] {500, 300, 1000, 300, 1});
        assertEquals(-3072 + 207 * 10.0, CtPresets.paddingTop(padded, volvis.volume.Histogram.of(padded, 512)), 1e-9);
        // a minimum of -1500 is not padding; -1501 is
        Volume at = of(DataType.SHORT, new double[] {-1500, -1000, 40, 2048}, new int[] {500, 300, 1000, 1});
        assertTrue(Double.isNaN(CtPresets.paddingTop(at, volvis.volume.Histogram.of(at, 512))));
        Volume below = of(DataType.SHORT, new double[] {-1501, -1000, 40, 2048}, new int[] {500, 300, 1000, 1});
        assertEquals(-1000, CtPresets.paddingTop(below, volvis.volume.Histogram.of(below, 512)), 7.0, "within a bin of -1000");
        // without a gap of more than a twentieth (25 of 512 bins) it is data: bins of 8 units from -2048, data in bin 25
        Volume close = of(DataType.SHORT, new double[] {-2048, -2048 + 25 * 8 + 1, 40, 2048}, new int[] {500, 300, 1000, 1});
        assertTrue(Double.isNaN(CtPresets.paddingTop(close, volvis.volume.Histogram.of(close, 512))), "a gap of 24 bins");
        Volume far = of(DataType.SHORT, new double[] {-2048, -2048 + 26 * 8 + 1, 40, 2048}, new int[] {500, 300, 1000, 1});
        assertEquals(-2048 + 26 * 8, CtPresets.paddingTop(far, volvis.volume.Histogram.of(far, 512)), 1e-9, "a gap of 25 bins");
    }

    @Test
    void thePercentileIsTheFirstBinReachingIt() {
        // 2000 voxels above the air: 0.995 of them is 1990, reached exactly at 1402 (1200 + 790)
        Volume v = of(DataType.SHORT, new double[] {0, 1002, 1402, 1802, 2048}, new int[] {1500, 1200, 790, 9, 1});
        assertEquals(1990, 0.995 * 2000, 0);
        assertEquals(1402, CtPresets.levels(v)[1], 1e-9);
    }

    @Test
    void withoutAirSpikeTheLowestBinIsStillLeftOut() {
        // no bin is over its share, but the bottom one is never soft tissue
        Volume v = of(DataType.SHORT, new double[] {0, 1002, 1402, 2048}, new int[] {12, 10, 8, 1});
        assertEquals(1002, CtPresets.levels(v)[0], 1e-9);
    }

    @Test
    void theAirSpikeIsEveryBottomBinOverTwiceItsShare() {
        // air at 0 and at 6 (bins 0 and 1): the second air bin holds more than soft tissue, and is still air
        Volume v = of(DataType.SHORT, new double[] {0, 6, 1002, 1402, 2048}, new int[] {1500, 1200, 1000, 790, 1});
        assertEquals(1002, CtPresets.levels(v)[0], 1e-9);
    }

    @Test
    void aBottomBinOfExactlyTwiceItsShareIsNotAir() {
        // 2560 voxels: a share of 2 * 2560 / 512 = 10. Bin 1 holds exactly 10, so it is tissue, and with it the
        // 99.5th percentile of the 209 voxels above the air (207.955) is reached in bin 250, soft tissue's own,
        // so dense falls back to the maximum; were bin 1 air, 198 of 199 would fall short and dense be bin 511
        Volume v = of(DataType.SHORT, new double[] {0, 6, 1002, 2048}, new int[] {2351, 10, 198, 1});
        assertArrayEquals(new double[] {1002, 2048}, CtPresets.levels(v), 1e-9);
    }

    @Test
    void anAirSpikeStopsAtATenthOfTheBins() {
        // 51 bins (a tenth of 512) over their share, then bin 51 holds the most: it is soft tissue, though over its share too
        int bins = 60;
        double[] value = new double[bins + 1];
        int[] count = new int[bins + 1];
        for (int b = 0; b < bins; b++) {
            value[b] = 4 * b + 2;
            count[b] = b == 51 ? 300 : 100;
        }
        value[bins] = 2048;
        count[bins] = 1;
        // values 2 to 2048: bins 2046 / 512 wide, value 4 b + 2 in bin b
        assertEquals(2 + 51.5 * 2046 / 512, CtPresets.levels(of(DataType.SHORT, value, count))[0], 1e-9);
    }

    @Test
    void whenAllAboveTheAirIsOneBinDenseIsTheMaximum() {
        // 1002 and the maximum 1003 share the last of 512 bins: dense would be soft, so it is the maximum
        Volume v = of(DataType.SHORT, new double[] {0, 1002, 1003}, new int[] {1500, 1000, 1});
        double[] l = CtPresets.levels(v);
        assertEquals(511.5 * 1003 / 512, l[0], 1e-9);
        assertEquals(1003, l[1], 0, "dense falls back to the maximum");
        // and the preset ends there, without a second point at the maximum
        TransferFunction tf = CtPresets.create("ct-bone", v, 0.4);
        assertEquals(4, tf.size(), "the minimum, two knots and dense");
        assertEquals(1003, tf.point(3).value(), 0);
    }

    /** The knots of a preset: {fraction of the way from soft to dense, opacity as a share of the top}. */
    private static void assertKnots(String name, double[][] knots) {
        Volume v = ct();
        double top = 0.4;
        TransferFunction tf = CtPresets.create(name, v, top);
        assertEquals(name, tf.name());
        double soft = 1002;
        double span = 400;
        assertEquals(knots.length + 3, tf.size(), name + ": the minimum, the knots, dense and the maximum");
        assertEquals(0, tf.point(0).value(), 0);
        assertEquals(0, tf.point(0).color().a(), 0);
        assertEquals(0, tf.point(0).color().r() + tf.point(0).color().g() + tf.point(0).color().b(), 0, "black at the minimum");
        for (int i = 0; i < knots.length; i++) {
            ControlPoint p = tf.point(i + 1);
            assertEquals(soft + knots[i][0] * span, p.value(), 1e-9, name + " knot " + i);
            assertEquals(knots[i][1] * top, p.color().a(), 1e-12, name + " knot " + i);
        }
        assertEquals(1402, tf.point(knots.length + 1).value(), 1e-9);
        assertEquals(top, tf.point(knots.length + 1).color().a(), 1e-12);
        assertEquals(2048, tf.point(knots.length + 2).value(), 0);
        assertEquals(top, tf.evaluate(2048).a(), 1e-12);
    }

    @Test
    void eachPresetHasItsKnotsBetweenTheLevels() {
        assertKnots("ct-soft-tissue", new double[][] {{0.02, 0}, {0.08, 0.08}, {0.2, 0.02}, {0.4, 0}, {0.55, 0.7}});
        assertKnots("ct-bone", new double[][] {{0.45, 0}, {0.6, 0.6}});
        assertKnots("ct-vessels", new double[][] {{0.22, 0}, {0.3, 0.5}, {0.45, 0.6}, {0.6, 0.9}});
        // vessels are red, soft tissue warm, bone ivory
        TFColor vessel = CtPresets.create("ct-vessels", ct(), 0.4).evaluate(1002 + 0.35 * 400);
        assertTrue(vessel.r() > 3 * vessel.g() && vessel.r() > 3 * vessel.b(), "red: " + vessel);
        TFColor skin = CtPresets.create("ct-soft-tissue", ct(), 0.4).evaluate(1002 + 0.08 * 400);
        assertTrue(skin.r() > skin.g() && skin.g() > skin.b(), "warm: " + skin);
        TFColor bone = CtPresets.create("ct-bone", ct(), 0.4).evaluate(1402);
        assertTrue(bone.r() >= bone.g() && bone.g() > bone.b() && bone.b() > 0.9, "ivory: " + bone);
    }

    @Test
    void anUnknownPresetNamesTheKnownOnes() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> CtPresets.create("ct-lung", ct(), 0.4));
        assertEquals("no CT preset 'ct-lung' (ct-soft-tissue, ct-bone, ct-vessels)", e.getMessage());
    }
}
