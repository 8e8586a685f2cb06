package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import javax.swing.JFormattedTextField;
import javax.swing.JSpinner;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;

/** The editors' number fields (the 1D opacity, the 2D fields): what they show as the selection and the axes change. */
class NumberSpinnerTest {
    private static String shown(NumberSpinner s) {
        JFormattedTextField f = ((JSpinner.DefaultEditor) s.getEditor()).getTextField();
        return f.getText();
    }

    @Test
    void aBlankFieldStaysBlankWhenTheAxisZoomChangesItsStep() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            NumberSpinner s = new NumberSpinner("opacity", 6, 0.01);
            s.show(0.635135);
            assertEquals("0.635135", shown(s));
            // the point deselected (another preset loaded), then the opacity axis zoomed by the wheel
            s.blank();
            s.setStep(0.005);
            assertEquals("", shown(s), "the last point's opacity came back in the disabled field");
            // a new selection shows its value again, and then a zoom keeps it
            s.show(0.25);
            s.setStep(0.01);
            assertEquals("0.25", shown(s));
        });
    }
}
