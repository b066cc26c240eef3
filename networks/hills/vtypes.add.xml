<additional>
    <!-- slow vehicles: the paper's UAVs fly at most 5 m/s -->
    <vType id="car" vClass="passenger" maxSpeed="3.0" accel="0.8" decel="2.0" sigma="0.5" length="4.5"/>
</additional>
