<?xml version="1.0" encoding="UTF-8"?>
<!--
  An example system structure for the Open Simulation Platform (libcosim, ecos): the towed system
  alone, in dynamic mode (mode = 3), steered by ship.yawRate (turnRateSource = 2), at 15 kn with
  520 ft of cable payed out. Put it beside TowedSystem.fmu; put the FMU's OspModelDescription.xml
  beside them as TowedSystem_OspModelDescription.xml to connect by variable groups.

  To tow behind a ship model, add it as a simulator and connect its outputs to the towed system's
  input groups (ship.speed: LinearVelocity, ship.yawRate: AngularVelocity, ship.heading:
  AngularDisplacement), for example

    <Connections>
      <VariableGroupConnection>
        <VariableGroup simulator="ship" name="yawRate"/>
        <VariableGroup simulator="towedSystem" name="ship.yawRate"/>
      </VariableGroupConnection>
    </Connections>

  where "yawRate" is the ship model's AngularVelocity group. The choices are Integers:
  mode 1 = fast, 2 = accurate, 3 = dynamic; turnRateSource 1 = heading, 2 = yawRate;
  fastHeadingDifference 1 = paperDegree2, 2 = paperDegree4, 3 = table.
-->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.2</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="towedSystem" source="TowedSystem.fmu" stepSize="0.2">
      <InitialValues>
        <InitialValue variable="mode">
          <Integer value="3"/>
        </InitialValue>
        <InitialValue variable="turnRateSource">
          <Integer value="2"/>
        </InitialValue>
        <InitialValue variable="ship.speed">
          <Real value="7.716666666666667"/>
        </InitialValue>
        <InitialValue variable="cablePayedOut">
          <Real value="158.496"/>
        </InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
</OspSystemStructure>
