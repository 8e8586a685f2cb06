package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** The Load tab's value range names the values that are NaN or infinite, as {@code info} does. */
class LoadPanelRangeTest {
    private static Volume of(float... values) {
        return new Volume("v", DataType.FLOAT, new int[] {values.length, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, values);
    }

    @Test
    void theRangeSaysHowManyValuesWereNotFiniteAndWhenNoneWas() {
        assertEquals("1 .. 8", LoadPanel.rangeText(of(1, 2, 8)));
        assertEquals("1 .. 8  (2 NaN or infinite)", LoadPanel.rangeText(of(1, Float.NaN, 8, Float.NEGATIVE_INFINITY)));
        assertEquals("no finite values", LoadPanel.rangeText(of(Float.NaN, Float.POSITIVE_INFINITY)));
    }
}
